#pragma once
// Small facts about triangles and their sides by node ids, shared by the operations that cut the mesh
// (FaultSplit, DamageZoneSplit). Exact integer tests, no round-off.
#include "fracas/MeshData.hpp"

#include <algorithm>
#include <array>

namespace fracas::mesh {

using Triangle = std::array<long long, 3>;

// Does triangle t have the directed side a->b? Triangles are counter-clockwise, so the third node is then on the
// left of a->b (cross(b - a, c - a) > 0); a triangle holding b->a has it on the right.
inline bool hasSide(const Triangle& t, long long a, long long b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  }
  return false;
}

inline bool holds(const Triangle& t, long long node) { return std::find(t.begin(), t.end(), node) != t.end(); }

// The undirected key of side (a, b).
inline Edge sorted(long long a, long long b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace fracas::mesh
