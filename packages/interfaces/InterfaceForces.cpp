#include "fracas/interfaces/InterfaceForces.hpp"

#include "fracas/interfaces/InterfaceBlockKernel.hpp"

namespace fracas::interfaces {

void computeInterfaceForces(const HostInterfaceKernel& kernel, int numInterfaces, LoopBatch* loops) {
  using Blocked = BlockedInterfaceForces<MemSpace, ConstNodalView>;
  Blocked::requireContiguousSlots(kernel);
  const Blocked forces{kernel, numInterfaces};
  LoopBatch::addOrRun(loops, "fracas::interface_forces", (numInterfaces + kBlockInterfaces - 1) / kBlockInterfaces,
                      [forces](int first, int last) {
                        for (int block = first; block < last; ++block) forces(block);
                      });
}

}  // namespace fracas::interfaces
