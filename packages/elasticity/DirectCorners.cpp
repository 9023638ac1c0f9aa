#include "fracas/elasticity/DirectCorners.hpp"

#include <vector>

namespace fracas::elasticity {

DirectCorners directCorners(const Discretization& mesh) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementCornerGather().offsets);
  const auto slots = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementCornerGather().slots);
  const int numOwned = static_cast<int>(offsets.extent(0)) - 1;
  DirectCorners direct;
  direct.target = Kokkos::View<int*, MemSpace>("direct corner targets", 3 * mesh.numLocalElements());
  const auto target = Kokkos::create_mirror_view(direct.target);
  Kokkos::deep_copy(target, -1);
  std::vector<std::vector<LO>> shared(numOwned > 0 ? numOwned : 0);
  for (int i = 0; i < numOwned; ++i) {
    if (offsets(i + 1) - offsets(i) == 1) {
      target(slots(offsets(i))) = i;
      ++direct.count;
      continue;
    }
    for (int k = offsets(i); k < offsets(i + 1); ++k) shared[i].push_back(slots(k));
  }
  Kokkos::deep_copy(direct.target, target);
  direct.shared = gatherListsFromSlots(shared);
  return direct;
}

}  // namespace fracas::elasticity
