#include "fracas/faults/FaultNodes.hpp"

#include <cmath>

namespace fracas::faults {

std::vector<FaultNode> faultNodes(const MeshData& mesh, const SplitLine& split) {
  std::vector<FaultNode> nodes;
  const auto vertices = lineVertices(mesh, split.plus);
  for (size_t i = 0; i < vertices.size(); ++i)
    if (split.plus[i] != split.minus[i]) {
      nodes.push_back(vertices[i]);
      nodes.back().minus = split.minus[i];
    }
  return nodes;
}

std::vector<FaultNode> lineVertices(const MeshData& mesh, const std::vector<long long>& points) {
  const size_t n = points.size();
  std::vector<double> along(n, 0.0);
  std::vector<std::array<double, 2>> direction(n > 0 ? n - 1 : 0);
  std::vector<double> segment(n > 0 ? n - 1 : 0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const auto& a = mesh.nodes[points[i]];
    const auto& b = mesh.nodes[points[i + 1]];
    segment[i] = std::hypot(b[0] - a[0], b[1] - a[1]);
    direction[i] = {(b[0] - a[0]) / segment[i], (b[1] - a[1]) / segment[i]};
    along[i + 1] = along[i] + segment[i];
  }
  std::vector<FaultNode> nodes;
  for (size_t i = 0; i < n; ++i) {
    // Average the directions of the adjacent segments (a bend gets the bisector), weighted equally.
    double tx = 0.0, ty = 0.0, length = 0.0;
    if (i > 0) {
      tx += direction[i - 1][0];
      ty += direction[i - 1][1];
      length += 0.5 * segment[i - 1];
    }
    if (i + 1 < n) {
      tx += direction[i][0];
      ty += direction[i][1];
      length += 0.5 * segment[i];
    }
    const double norm = std::hypot(tx, ty);
    tx /= norm;
    ty /= norm;
    nodes.push_back({points[i], points[i], mesh.nodes[points[i]], along[i], {-ty, tx}, {tx, ty}, length});
  }
  return nodes;
}

}  // namespace fracas::faults
