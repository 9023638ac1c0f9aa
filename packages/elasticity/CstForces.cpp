#include "fracas/elasticity/CstForces.hpp"

#include "fracas/elasticity/CstBlockKernel.hpp"

namespace fracas::elasticity {

void computeElementForces(const HostCstKernel& kernel, int numElements) {
  BlockedCstForces<ExecSpace, MemSpace, ConstNodalView>::run(kernel, numElements);
}

}  // namespace fracas::elasticity
