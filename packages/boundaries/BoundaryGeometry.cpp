#include "fracas/boundaries/BoundaryGeometry.hpp"

#include "fracas/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace fracas::boundaries {

std::vector<EdgeGeometry> boundaryEdgeGeometry(const MeshData& mesh, const std::vector<Edge>& edges,
                                               const std::string& boundaryName) {
  // The third node of the triangle(s) holding each wanted edge.
  std::map<std::pair<long long, long long>, std::vector<long long>> opposite;
  for (const auto& e : edges) opposite[{std::min(e[0], e[1]), std::max(e[0], e[1])}];
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      const long long a = t[c], b = t[(c + 1) % 3];
      auto it = opposite.find({std::min(a, b), std::max(a, b)});
      if (it != opposite.end()) it->second.push_back(t[(c + 2) % 3]);
    }
  std::vector<EdgeGeometry> geometry;
  geometry.reserve(edges.size());
  for (const auto& e : edges) {
    const auto& third = opposite.at({std::min(e[0], e[1]), std::max(e[0], e[1])});
    if (third.size() != 1)
      throw InputError("boundary '" + boundaryName + "' has an edge (nodes " + std::to_string(e[0]) + ", " +
                       std::to_string(e[1]) + ") that is not on the outer boundary of the mesh");
    const auto& pa = mesh.nodes[e[0]];
    const auto& pb = mesh.nodes[e[1]];
    const auto& pc = mesh.nodes[third[0]];
    const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
    const double length = std::hypot(dx, dy);
    std::array<double, 2> n{dy / length, -dx / length};
    if (n[0] * (pc[0] - pa[0]) + n[1] * (pc[1] - pa[1]) > 0.0) n = {-n[0], -n[1]};
    geometry.push_back({n, length});
  }
  return geometry;
}

}  // namespace fracas::boundaries
