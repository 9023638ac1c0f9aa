#pragma once
// The interface forces of a set on this build's backend, through the blocked kernel (InterfaceBlockKernel.hpp,
// whose elastic-range law the loader picks for the CPU: AVX-512, AVX2 or the x86-64 baseline).
#include "fracas/Module.hpp"
#include "fracas/interfaces/InterfaceKernel.hpp"

namespace fracas::interfaces {

using HostInterfaceKernel = InterfaceForceKernel<MemSpace, ConstNodalView>;

// Queued in `loops` where given (LoopBatch.hpp), else run at once.
void computeInterfaceForces(const HostInterfaceKernel& kernel, int numInterfaces, LoopBatch* loops = nullptr);

}  // namespace fracas::interfaces
