#include "fracas/elasticity/CstForces.hpp"

#include "fracas/elasticity/CstBlockKernel.hpp"

namespace fracas::elasticity {

void computeElementForces(const HostCstKernel& kernel, int numElements, LoopBatch* loops) {
  using Blocked = BlockedCstForces<ExecSpace, MemSpace, ConstNodalView>;
  const Blocked forces{kernel, numElements};
  LoopBatch::addOrRun(loops, "fracas::cst_forces", (numElements + Blocked::N - 1) / Blocked::N,
                      [forces](int first, int last) {
                        for (int block = first; block < last; ++block) forces(block);
                      });
}

void computeElementForces(const HostCstKernel& kernel, int numElements,
                          const Kokkos::View<const int*, MemSpace>& blocks) {
  BlockedCstForces<ExecSpace, MemSpace, ConstNodalView>::runBlocks(kernel, numElements, blocks);
}

}  // namespace fracas::elasticity
