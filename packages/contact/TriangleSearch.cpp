#include "fracas/contact/TriangleSearch.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace fracas::contact {

namespace {

struct CellHash {
  size_t operator()(const std::pair<long long, long long>& c) const {
    return std::hash<long long>()(c.first * 73856093LL ^ c.second * 19349663LL);
  }
};

}  // namespace

std::vector<ContactPair> TriangleSearch::find(const std::vector<std::array<double, 2>>& x,
                                              const std::vector<int>& slaves, const std::vector<int>& activeTriangles,
                                              const std::vector<char>& activeFace) const {
  const auto& nodes = surfaces_.nodes();
  const auto& triangles = surfaces_.triangles();
  const double cell = surfaces_.largestEdge();
  auto key = [cell](double px, double py) {
    return std::make_pair(static_cast<long long>(std::floor(px / cell)), static_cast<long long>(std::floor(py / cell)));
  };
  std::unordered_map<std::pair<long long, long long>, std::vector<int>, CellHash> bins;
  for (int t : activeTriangles) {
    const auto& c = triangles[t].nodes;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], x[c[k]][d]);
        hi[d] = std::max(hi[d], x[c[k]][d]);
      }
    const auto from = key(lo[0], lo[1]), to = key(hi[0], hi[1]);
    for (long long i = from.first; i <= to.first; ++i)
      for (long long j = from.second; j <= to.second; ++j) bins[{i, j}].push_back(t);  // ascending t per cell
  }
  std::vector<ContactPair> pairs;
  for (int q : slaves) {
    const auto found = bins.find(key(x[q][0], x[q][1]));
    if (found == bins.end()) continue;
    const ContactNode& node = nodes[q];
    int bestFace = -1;
    double bestDepth = INFINITY;
    for (int t : found->second) {
      const ContactTriangle& tri = triangles[t];
      if (tri.body == node.body && node.body < 0) continue;  // a boundary body does not touch itself
      bool excluded = false;
      for (int k = 0; k < 3 && !excluded; ++k) {
        const int c = tri.nodes[k];
        if (c == q) excluded = true;
        else if (node.twinRadius > 0.0 && nodes[c].reference == node.reference &&
                 std::hypot(x[c][0] - x[q][0], x[c][1] - x[q][1]) <= node.twinRadius)
          excluded = true;
      }
      if (excluded) continue;
      // Inside: behind all three sides; the depth is the distance to the nearest active face.
      double depth = INFINITY;
      int face = -1;
      bool inside = true;
      for (int j = 0; j < 3 && inside; ++j) {
        const double g = outwardDistance(x[tri.nodes[j]], x[tri.nodes[(j + 1) % 3]], x[q]);
        if (!(g < 0.0)) inside = false;
        else if (tri.faces[j] >= 0 && activeFace[tri.faces[j]] && -g < depth) {
          depth = -g;
          face = tri.faces[j];
        }
      }
      if (inside && face >= 0 && depth < bestDepth) {
        bestDepth = depth;
        bestFace = face;
      }
    }
    if (bestFace >= 0) pairs.push_back({q, bestFace});
  }
  return pairs;
}

}  // namespace fracas::contact
