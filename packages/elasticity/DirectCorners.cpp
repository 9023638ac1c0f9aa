#include "fracas/elasticity/DirectCorners.hpp"

#include "fracas/ViewHelpers.hpp"

#include <string>
#include <vector>

namespace fracas::elasticity {

std::vector<int> consecutiveBlockStarts(const std::vector<int>& cornerValues, int blockSize) {
  const int numElements = static_cast<int>(cornerValues.size()) / 3;
  std::vector<int> first((numElements + blockSize - 1) / blockSize, -1);
  for (size_t b = 0; b < first.size(); ++b) {
    const int c0 = 3 * blockSize * static_cast<int>(b), v0 = cornerValues[c0];
    bool consecutive = c0 + 3 * blockSize <= 3 * numElements && v0 >= 0;
    for (int c = 0; c < 3 * blockSize && consecutive; ++c) consecutive = cornerValues[c0 + c] == v0 + c;
    if (consecutive) first[b] = v0;
  }
  return first;
}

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
  std::vector<int> cornerNodes(3 * mesh.numLocalElements()), cornerTargets(cornerNodes.size());
  for (size_t c = 0; c < cornerNodes.size(); ++c) {
    cornerNodes[c] = nodes(c / 3, c % 3);
    cornerTargets[c] = target(c);
  }
  const auto toView = [](const std::string& label, const std::vector<int>& values) {
    return hostFilled<Kokkos::View<int*, MemSpace>>(label, values.size(), [&](size_t b) { return values[b]; });
  };
  direct.blockFirstNode = toView("consecutive block nodes", consecutiveBlockStarts(cornerNodes, blockSize));
  direct.blockFirstTarget = toView("consecutive block targets", consecutiveBlockStarts(cornerTargets, blockSize));
  return direct;
}

}  // namespace fracas::elasticity
