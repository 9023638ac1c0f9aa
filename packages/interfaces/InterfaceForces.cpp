#include "fracas/interfaces/InterfaceForces.hpp"

#include "fracas/interfaces/InterfaceBlockKernel.hpp"

namespace fracas::interfaces {

void computeInterfaceForces(const HostInterfaceKernel& kernel, int numInterfaces) {
  BlockedInterfaceForces<MemSpace, ConstNodalView>::run<ExecSpace>(kernel, numInterfaces);
}

}  // namespace fracas::interfaces
