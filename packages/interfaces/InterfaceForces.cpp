#include "fracas/interfaces/InterfaceForces.hpp"

#include "fracas/interfaces/InterfaceBlockKernel.hpp"

namespace fracas::interfaces {

void computeInterfaceForces(const HostInterfaceKernel& kernel, int numInterfaces, LoopBatch* loops) {
  using Blocked = BlockedInterfaceForces<MemSpace, ConstNodalView>;
  if (!loops) {
    Blocked::run<ExecSpace>(kernel, numInterfaces);
    return;
  }
  if (!kernel.slot.span_is_contiguous()) throw std::logic_error("BlockedInterfaceForces: padded slot view");
  const Blocked forces{kernel, numInterfaces};
  loops->add("fracas::interface_forces", (numInterfaces + kBlockInterfaces - 1) / kBlockInterfaces,
             [forces](int first, int last) {
               for (int block = first; block < last; ++block) forces(block);
             });
}

}  // namespace fracas::interfaces
