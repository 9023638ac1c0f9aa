#pragma once
// The blocked kernels built for AVX2 alone (Avx2Kernels.cpp is compiled with -mavx2 and FRACAS_NO_CPU_CLONES), on
// displacement views of a type of their own (unmanaged), so that these instantiations never meet the baseline
// ones of the tests under one name. On a CPU with AVX-512 the library runs its AVX-512 clone, so this is how the
// block tests still check, bit for bit, the code that an AVX2-only CPU runs.
#include "PortabilityCases.hpp"
#include "fracas/Types.hpp"

namespace fracas::portability {

// Whether this build has the AVX2 kernels (x86-64 with GCC or Clang) and the CPU runs them.
bool avx2KernelsRunHere();
// InterfaceCase::run(steps) through the AVX2 build of the blocked interface kernel.
void runInterfacesAvx2(InterfaceCase<fracas::ExecSpace>& c, int steps);
// ElementCase::run() through the AVX2 build of the blocked element kernel.
void runElementsAvx2(ElementCase<fracas::ExecSpace>& c);

}  // namespace fracas::portability
