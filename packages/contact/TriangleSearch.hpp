#pragma once
// The contact search proper (host, deterministic): which slave nodes lie inside which active triangles. A
// uniform grid of cells as large as the longest candidate edge lists each active triangle in every cell its
// current bounding box touches; a node tests only the triangles of its own cell. Inside a triangle, the node
// meets the triangle's active face it is closest to; inside several, the one it penetrates least (ties: the
// lowest triangle). Excluded: the node's own triangles, triangles of its own boundary surface, and triangles
// with a corner at the node's twin while the two are within the twin radius (their fixed pair acts).
#include "fracas/contact/ContactSurfaces.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace fracas::contact {

struct ContactPair {
  int slave;     // node index
  int face;      // face index
};

class TriangleSearch {
 public:
  explicit TriangleSearch(const ContactSurfaces& surfaces) : surfaces_(surfaces) {}
  // `x`: current position of every node (only the active triangles' nodes are read); `activeFace`: per face.
  // Returns the pairs in ascending slave order.
  std::vector<ContactPair> find(const std::vector<std::array<double, 2>>& x, const std::vector<int>& slaves,
                                const std::vector<int>& activeTriangles, const std::vector<char>& activeFace) const;

 private:
  const ContactSurfaces& surfaces_;
};

// Signed distance of point p from the line a -> b along its right-hand (outward) normal: negative on the left,
// inside a counter-clockwise triangle.
inline double outwardDistance(const std::array<double, 2>& a, const std::array<double, 2>& b,
                              const std::array<double, 2>& p) {
  const double tx = b[0] - a[0], ty = b[1] - a[1];
  return ((p[0] - a[0]) * ty - (p[1] - a[1]) * tx) / std::sqrt(tx * tx + ty * ty);
}

}  // namespace fracas::contact
