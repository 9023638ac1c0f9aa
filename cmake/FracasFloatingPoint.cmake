# Floating-point options of every target that compiles Fracas' kernels (the library, the tests, the portability
# project). No fused multiply-adds: every build rounds the same way on any CPU, so the blocked and the general
# interface paths, the backends and the rank counts agree to the bit even with -march=native. No trapping math
# (Fracas never traps on floating-point exceptions): the compiler may then compute both sides of a choice and
# select, which is what vectorises the blocked kernels. Neither option changes a computed value.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(FRACAS_FLOATING_POINT_OPTIONS -ffp-contract=off -fno-trapping-math)
else()
  set(FRACAS_FLOATING_POINT_OPTIONS "")
endif()
