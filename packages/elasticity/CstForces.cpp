#include "fracas/elasticity/CstForces.hpp"

#include "fracas/elasticity/CstBlockKernel.hpp"

namespace fracas::elasticity {

void computeElementForces(const HostCstKernel& kernel, int numElements) {
  BlockedCstForces<ExecSpace, MemSpace, ConstNodalView>::run(kernel, numElements);
}

void computeElementForces(const HostCstKernel& kernel, int numElements,
                          const Kokkos::View<const int*, MemSpace>& blocks) {
  BlockedCstForces<ExecSpace, MemSpace, ConstNodalView>::runBlocks(kernel, numElements, blocks);
}

}  // namespace fracas::elasticity
