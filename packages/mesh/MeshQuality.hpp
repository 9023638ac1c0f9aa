#pragma once
// Checks that every triangle is usable (not degenerate, counter-clockwise) and summarises the mesh: the
// explicit time step follows the smallest altitude, accuracy the edge lengths, robustness the worst shape.
#include "fracas/MeshData.hpp"

#include <array>

namespace fracas {

struct MeshQuality {
  long long elements, nodes;
  double minQuality;   // 4 sqrt(3) A / (l1^2 + l2^2 + l3^2): 1 for equilateral, -> 0 for slivers
  double minEdge;      // [m]
  double maxEdge;      // [m]
  double minAltitude;  // [m], the smallest height of any triangle
  double area;         // [m^2], total
  long long worstElement = -1;             // the element of minQuality
  std::array<double, 2> worstCentroid{};   // [m], its centroid
  double medianAltitude = 0.0;             // [m], the median over elements of their smallest height
};

// Below this quality --check warns: such a sliver sets the explicit step (its altitude is a small fraction of its
// edges) and the run pays for it in steps.
inline constexpr double poorQuality = 0.05;

// Throws InputError, naming the first bad element, its node coordinates and how many are bad, if a triangle
// refers to a missing node, is degenerate (area <= 1e-12 x longest edge^2) or is clockwise; or if there are
// no triangles.
MeshQuality checkMesh(const MeshData& mesh);

}  // namespace fracas
