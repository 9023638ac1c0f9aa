// See Avx2Kernels.hpp. CMake compiles this file with -mavx2 where the compiler targets x86-64.
#define FRACAS_NO_CPU_CLONES
#include "Avx2Kernels.hpp"

namespace fracas::portability {

#if defined(__x86_64__) && defined(__AVX2__)
namespace {
using Mem = fracas::ExecSpace::memory_space;
using Avx2View = Kokkos::View<double**, Kokkos::LayoutLeft, Mem, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
}  // namespace

bool avx2KernelsRunHere() { return __builtin_cpu_supports("avx2"); }

void runInterfacesAvx2(InterfaceCase<fracas::ExecSpace>& c, int steps) {
  for (int step = 1; step <= steps; ++step) {
    c.advance(step);
    interfaces::BlockedInterfaceForces<Mem, Avx2View>::run<fracas::ExecSpace>(c.kernelOf<Avx2View>(step), c.n);
    Kokkos::fence();
  }
}

void runElementsAvx2(ElementCase<fracas::ExecSpace>& c) {
  elasticity::BlockedCstForces<fracas::ExecSpace, Mem, Avx2View>::run(c.kernel<Avx2View>(), c.numElements);
  gatherSlotsOn<fracas::ExecSpace>(c.offsets, c.slots, c.corners, c.force);
  Kokkos::fence();
}
#else
bool avx2KernelsRunHere() { return false; }
void runInterfacesAvx2(InterfaceCase<fracas::ExecSpace>&, int) {}
void runElementsAvx2(ElementCase<fracas::ExecSpace>&) {}
#endif

}  // namespace fracas::portability
