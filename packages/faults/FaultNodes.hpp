#pragma once
// The split node pairs of one fault, in order along it, with the geometry the traction law needs.
#include "fracas/MeshData.hpp"
#include "fracas/mesh/FaultSplit.hpp"

#include <array>
#include <vector>

namespace fracas::faults {

struct FaultNode {
  long long plus, minus;          // global node ids (plus: the side the normal points to)
  std::array<double, 2> position;  // [m]
  double along;                    // distance from the fault's first point [m]
  std::array<double, 2> normal;    // unit, left of the fault direction (towards the plus side)
  std::array<double, 2> tangent;   // unit, along the fault; normal = (-tangent_y, tangent_x)
  double length;                   // the node's share of the fault length [m] (its "area" per unit thickness)
};

// One entry per split node of `split` (fault tips, which stay joined, are left out).
std::vector<FaultNode> faultNodes(const MeshData& mesh, const SplitLine& split);
// One entry per point of a polyline given by node ids (plus = minus = the id), tips included.
std::vector<FaultNode> lineVertices(const MeshData& mesh, const std::vector<long long>& points);

}  // namespace fracas::faults
