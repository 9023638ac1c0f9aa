#pragma once
// Element corners whose node no other element touches (every node of a damage zone, whose elements share no
// nodes) add their force straight into that node's force, so that the corner gather sums only the shared nodes.
// The same to the bit as gathering them: the force starts at +0 and a sum that starts at +0 is never -0, so
// f + c (the direct write) and f + (0 + c) (the gather's row of one slot) agree for every c, -0 included.
#include "fracas/Discretization.hpp"

#include <vector>

namespace fracas::elasticity {

struct DirectCorners {
  Kokkos::View<int*, MemSpace> target;  // per local corner 3 e + a: the owned node it adds into, or -1
  GatherLists shared;                   // the corner gather with the rows of those nodes empty
  // Per block of `blockSize` elements: n0 where element j of the block has the nodes n0 + 3 j + a, else -1; the
  // same for the targets (CstForceKernel::blockFirstNode, blockFirstTarget).
  Kokkos::View<int*, MemSpace> blockFirstNode, blockFirstTarget;
};

// From the mesh's corner gather: an owned node whose list holds one slot is that corner's target.
DirectCorners directCorners(const Discretization& mesh, int blockSize);

// Per block of `blockSize` elements, from one value per corner (values[3 e + a]): v0 where the block's values are
// v0, v0 + 1, ..., v0 + 3 blockSize - 1 with v0 >= 0, else -1 (a partial last block too).
std::vector<int> consecutiveBlockStarts(const std::vector<int>& cornerValues, int blockSize);

}  // namespace fracas::elasticity
