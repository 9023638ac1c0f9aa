#pragma once
// Scene->Mesh: the whole mesh, generated (gmsh or a structured grid) or read from a file, checked and with
// compact node ids and counter-clockwise triangles. Runs on one rank; see MeshBroadcast.hpp for the others.
#include "fracas/MeshData.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>

namespace fracas {

// Every parameter of Scene->Mesh, with defaults, units, ranges and documentation.
Teuchos::ParameterList meshValidParameters();
// The parameters of one sublist of Scene->Mesh->Lines (the sublist's name is the line's name).
Teuchos::ParameterList meshLineValidParameters();

// Validates `meshList` (filling in defaults) and builds the mesh it describes. A relative `File` is taken
// relative to `sceneDirectory`. Anything wrong with the input, the mesh file or the resulting mesh is an
// InputError that names the cause.
//
// Named edge sets: boundaries "left", "right", "bottom", "top" of a rectangle run in increasing x (bottom,
// top) or y (left, right); every line of Lines runs from its first point to its last. Each edge is oriented
// along its set's direction, and consecutive edges share a node.
MeshData buildMesh(Teuchos::ParameterList& meshList, const std::string& sceneDirectory);

}  // namespace fracas
