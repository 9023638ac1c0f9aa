#pragma once
// Source = structured: a regular grid of cells, each split into two right triangles. The diagonals alternate
// like a checkerboard so that the mesh has no preferred diagonal direction.
#include "fracas/MeshData.hpp"
#include "fracas/mesh/MeshSettings.hpp"

namespace fracas::mesh {

// Nodes row by row from the bottom-left corner, x fastest; triangles cell by cell in the same order.
MeshData structuredMesh(const StructuredSettings& settings);

}  // namespace fracas::mesh
