#pragma once
// Only one rank runs gmsh; the others receive the identical MeshData. Collective on `comm`.
#include "fracas/MeshData.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <string>

namespace fracas {

// `mesh` on `root` is copied to every other rank (replacing what they held).
void broadcastMesh(MeshData& mesh, const Teuchos::Comm<int>& comm, int root = 0);

// buildMesh on `root`, then the mesh on every rank. If building fails on root, every rank throws the same
// error (InputError or RunError, same message) instead of waiting for a mesh that never comes. On every
// rank `meshList` ends up validated, with its defaults filled in.
MeshData buildMeshOnRoot(Teuchos::ParameterList& meshList, const std::string& sceneDirectory,
                         const Teuchos::Comm<int>& comm, int root = 0);

}  // namespace fracas
