#pragma once
// FRACAS_CPU_CLONES marks a function that GCC compiles three times on x86-64, for AVX-512, AVX2 and the baseline,
// the dynamic loader picking what the CPU runs (eight ends of an interface block fill one AVX-512 vector);
// elsewhere (and with FRACAS_NO_CPU_CLONES) it is compiled once, inline. No clone fuses multiply-adds
// (cmake/FracasFloatingPoint.cmake), so all round alike: only the vector width differs. A marked function is never
// inlined (the loader must pick it), so it should carry a loop's worth of work.
#include <Kokkos_Macros.hpp>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(FRACAS_NO_CPU_CLONES)
#define FRACAS_CPU_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), noinline))
#else
#define FRACAS_CPU_CLONES KOKKOS_INLINE_FUNCTION
#endif
