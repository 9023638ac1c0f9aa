#pragma once
// Source = generate: gmsh meshes the rectangle with triangles (Frontal-Delaunay, one thread, so the same
// input gives the same mesh), the embedded lines as mesh edges, the size growing linearly from the fine size
// on the lines to the element size at the growth distance.
#include "fracas/MeshData.hpp"
#include "fracas/mesh/MeshSettings.hpp"

namespace fracas::mesh {

MeshData generateMesh(const GenerateSettings& settings);

}  // namespace fracas::mesh
