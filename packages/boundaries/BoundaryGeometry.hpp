#pragma once
// Outward unit normals and lengths of named boundary edges, from the mesh (the normal points away from the
// triangle that holds the edge, so it is right for any domain shape).
#include "fracas/MeshData.hpp"

#include <array>
#include <string>
#include <vector>

namespace fracas::boundaries {

struct EdgeGeometry {
  std::array<double, 2> normal;  // outward, unit
  double length;
};

// One entry per edge of `edges`, in the same order. Throws if an edge is not on the outer boundary.
std::vector<EdgeGeometry> boundaryEdgeGeometry(const MeshData& mesh, const std::vector<Edge>& edges,
                                               const std::string& boundaryName);

}  // namespace fracas::boundaries
