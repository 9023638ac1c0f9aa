#pragma once
// The element forces on this build's backend, through the blocked kernel (CstBlockKernel.hpp, whose damped path
// the loader picks for the CPU: AVX-512, AVX2 or the x86-64 baseline).
#include "fracas/Module.hpp"
#include "fracas/elasticity/CstKernel.hpp"

namespace fracas::elasticity {

using HostCstKernel = CstForceKernel<ExecSpace, MemSpace, ConstNodalView>;

// Queued in `loops` where given (LoopBatch.hpp), else run at once.
void computeElementForces(const HostCstKernel& kernel, int numElements, LoopBatch* loops = nullptr);
// The same over the listed blocks of kBlockElements elements only.
void computeElementForces(const HostCstKernel& kernel, int numElements,
                          const Kokkos::View<const int*, MemSpace>& blocks);

}  // namespace fracas::elasticity
