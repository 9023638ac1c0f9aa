#include "fracas/stations/StationPlacement.hpp"

#include "fracas/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracas::stations {

std::optional<ElementPoint> locateInMesh(const MeshData& mesh, const std::array<double, 2>& point) {
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto& t = mesh.triangles[e];
    const auto& a = mesh.nodes[t[0]];
    const auto& b = mesh.nodes[t[1]];
    const auto& c = mesh.nodes[t[2]];
    const double area2 = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (area2 == 0.0) continue;
    const double wb = ((point[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (point[1] - a[1])) / area2;
    const double wc = ((b[0] - a[0]) * (point[1] - a[1]) - (point[0] - a[0]) * (b[1] - a[1])) / area2;
    const double wa = 1.0 - wb - wc;
    constexpr double onEdge = -1e-12;  // a point on an edge or a node belongs to the first triangle found
    if (wa >= onEdge && wb >= onEdge && wc >= onEdge)
      return ElementPoint{static_cast<long long>(e), t, {wa, wb, wc}};
  }
  return std::nullopt;
}

FaultPoint projectOnFault(const std::vector<faults::FaultNode>& points, const std::array<double, 2>& point) {
  if (points.empty()) throw InputError("a fault station needs a fault with points");
  FaultPoint best;
  best.offset = std::numeric_limits<double>::infinity();
  if (points.size() == 1) {
    best.offset = std::hypot(point[0] - points[0].position[0], point[1] - points[0].position[1]);
    best.along = points[0].along;
    return best;
  }
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    const auto& p = points[k].position;
    const auto& q = points[k + 1].position;
    const double dx = q[0] - p[0], dy = q[1] - p[1], length2 = dx * dx + dy * dy;
    const double s = length2 > 0 ? std::clamp(((point[0] - p[0]) * dx + (point[1] - p[1]) * dy) / length2, 0.0, 1.0)
                                 : 0.0;
    const double offset = std::hypot(point[0] - (p[0] + s * dx), point[1] - (p[1] + s * dy));
    if (offset < best.offset) {
      best = {k, k + 1, s, (1 - s) * points[k].along + s * points[k + 1].along, offset};
    }
  }
  return best;
}

}  // namespace fracas::stations
