#include "fracas/elasticity/DirectCorners.hpp"

#include <string>
#include <vector>

namespace fracas::elasticity {

namespace {

// Per block: v0 where the block's values (3 per element) are v0, v0 + 1, ..., else -1; a partial last block -1.
template <class Values>
Kokkos::View<int*, MemSpace> firstOfConsecutive(const std::string& label, const Values& corner, int numElements,
                                                int blockSize) {
  const int blocks = (numElements + blockSize - 1) / blockSize;
  Kokkos::View<int*, MemSpace> first(label, blocks);
  const auto host = Kokkos::create_mirror_view(first);
  for (int b = 0; b < blocks; ++b) {
    const int e0 = b * blockSize, v0 = corner(3 * e0);
    bool consecutive = e0 + blockSize <= numElements && v0 >= 0;
    for (int c = 0; c < 3 * blockSize && consecutive; ++c) consecutive = corner(3 * e0 + c) == v0 + c;
    host(b) = consecutive ? v0 : -1;
  }
  Kokkos::deep_copy(first, host);
  return first;
}

}  // namespace

DirectCorners directCorners(const Discretization& mesh, int blockSize) {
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
      continue;
    }
    for (int k = offsets(i); k < offsets(i + 1); ++k) shared[i].push_back(slots(k));
  }
  Kokkos::deep_copy(direct.target, target);
  direct.shared = gatherListsFromSlots(shared);
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementNodes());
  const int ne = mesh.numLocalElements();
  direct.blockFirstNode = firstOfConsecutive(
      "consecutive block nodes", [&](int c) { return static_cast<int>(nodes(c / 3, c % 3)); }, ne, blockSize);
  direct.blockFirstTarget = firstOfConsecutive("consecutive block targets", [&](int c) { return target(c); }, ne,
                                               blockSize);
  return direct;
}

}  // namespace fracas::elasticity
