#pragma once
// Where the nucleation patch sits on a fault, and how much of it each fault node carries. A node stands for its
// tributary stretch of fault (half-way to each neighbour); its weakening weight is the share of that stretch
// inside the patch (abrupt) or the taper averaged over it (tapered). The weighted lengths then add up to the
// patch length on any mesh, whether or not nodes fall on the patch centre or edges.
#include "fracas/faults/FaultNodes.hpp"
#include "fracas/faults/FaultParameters.hpp"

#include <vector>

namespace fracas::faults {

struct PointOnFault {
  double along;     // [m] along-fault coordinate of the nearest point of the fault (the projection)
  double distance;  // [m] from the given point to it
};

// The projection of (x, y) on the polyline through `nodes` (in order along the fault).
PointOnFault projectOnFault(const std::vector<FaultNode>& nodes, double x, double y);

// The tributary stretch [from, to] of each node, along the fault.
struct Stretch {
  double from, to;
};
std::vector<Stretch> tributaryStretches(const std::vector<FaultNode>& nodes);

// The weight in [0, 1] of each node for a patch centred at `center` (along-fault).
std::vector<double> nucleationWeights(const std::vector<FaultNode>& nodes, const NucleationPatch& patch,
                                      double center);

}  // namespace fracas::faults
