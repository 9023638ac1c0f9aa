#include "fracas/faults/NucleationWeights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracas::faults {

PointOnFault projectOnFault(const std::vector<FaultNode>& nodes, double x, double y) {
  PointOnFault best{nodes.front().along, std::hypot(nodes.front().position[0] - x, nodes.front().position[1] - y)};
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const auto &a = nodes[k].position, &b = nodes[k + 1].position;
    const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
    const double t = std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / length2, 0.0, 1.0);
    const double distance = std::hypot(a[0] + t * dx - x, a[1] + t * dy - y);
    if (distance < best.distance) best = {nodes[k].along + t * (nodes[k + 1].along - nodes[k].along), distance};
  }
  return best;
}

std::vector<Stretch> tributaryStretches(const std::vector<FaultNode>& nodes) {
  const size_t n = nodes.size();
  std::vector<Stretch> stretches(n);
  for (size_t k = 0; k < n; ++k) {
    // Half-way to each neighbour; the end nodes reach as far as their own share of the length says (their
    // outer neighbour, a fault tip, is not a fault node).
    const double left = k > 0 ? 0.5 * (nodes[k].along - nodes[k - 1].along) : -1.0;
    const double right = k + 1 < n ? 0.5 * (nodes[k + 1].along - nodes[k].along) : -1.0;
    const double l = left >= 0 ? left : (right >= 0 ? nodes[k].length - right : 0.5 * nodes[k].length);
    const double r = right >= 0 ? right : nodes[k].length - l;
    stretches[k] = {nodes[k].along - l, nodes[k].along + r};
  }
  return stretches;
}

namespace {

// The taper at distance r from the patch centre: 1 inside, a cosine ramp of width w centred on the edge.
double taper(double r, double half, double w) {
  const double inner = half - 0.5 * w;
  if (r <= inner) return 1.0;
  if (r >= inner + w) return 0.0;
  return 0.5 * (1.0 + std::cos(M_PI * (r - inner) / w));
}

// The mean of the taper over [a, b] (positions relative to the centre), by the midpoint rule on fine pieces:
// the ramp is smooth, so 256 pieces of a stretch leave an error far below a part per million of its length.
double meanTaper(double a, double b, double half, double w) {
  constexpr int pieces = 256;
  const double h = (b - a) / pieces;
  double sum = 0.0;
  for (int i = 0; i < pieces; ++i) sum += taper(std::abs(a + (i + 0.5) * h), half, w);
  return sum / pieces;
}

}  // namespace

std::vector<double> nucleationWeights(const std::vector<FaultNode>& nodes, const NucleationPatch& patch,
                                      double center) {
  std::vector<double> weights(nodes.size(), 0.0);
  if (!patch.enabled) return weights;
  const auto stretches = tributaryStretches(nodes);
  const double half = 0.5 * patch.length;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const double a = stretches[k].from - center, b = stretches[k].to - center;
    if (!(b > a)) continue;
    if (!patch.tapered) {
      const double inside = std::max(0.0, std::min(b, half) - std::max(a, -half));
      weights[k] = inside / (b - a);
    } else {
      weights[k] = meanTaper(a, b, half, patch.taperWidth);
    }
  }
  return weights;
}

}  // namespace fracas::faults
