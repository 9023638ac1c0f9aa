#include "fracas/elasticity/ElementRates.hpp"

#include "fracas/elasticity/CstBlockKernel.hpp"
#include "fracas/ViewHelpers.hpp"

#include <utility>
#include <vector>

namespace fracas::elasticity {

namespace {

using IndexView = Kokkos::View<int*, MemSpace>;

IndexView indexView(const char* label, const std::vector<int>& values) {
  return hostFilled<IndexView>(label, values.size(), [&](size_t k) { return values[k]; });
}

// One rate's share, from the rate of every overlap node (1 fast) and the number of fast corners per element.
RateElements rateShare(const Discretization& mesh, const std::vector<char>& nodeFast,
                       const std::vector<int>& fastCorners, bool fast) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementCornerGather().offsets);
  const auto slots = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementCornerGather().slots);
  const auto owned = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.ownedElements());
  const auto computes = [&](size_t e) { return fast ? fastCorners[e] > 0 : fastCorners[e] < 3; };
  const auto dissipates = [&](size_t e) { return fast ? fastCorners[e] > 0 : fastCorners[e] == 0; };

  std::vector<int> blocks, dissipating, nodes;
  for (size_t e = 0; e < fastCorners.size(); ++e) {
    if (!computes(e)) continue;
    const int block = static_cast<int>(e) / kBlockElements;
    if (blocks.empty() || blocks.back() != block) blocks.push_back(block);
  }
  // The full corner gather's rows for this rate's nodes, empty rows for the others.
  std::vector<std::vector<LO>> slotsPerOwnedNode(offsets.extent(0) - 1);
  for (size_t i = 0; i < slotsPerOwnedNode.size(); ++i) {
    if ((nodeFast[i] != 0) != fast) continue;
    nodes.push_back(static_cast<int>(i));
    slotsPerOwnedNode[i].assign(slots.data() + offsets(i), slots.data() + offsets(i + 1));
  }
  for (size_t k = 0; k < owned.extent(0); ++k)
    if (dissipates(owned(k))) dissipating.push_back(static_cast<int>(k));
  RateElements share;
  share.blocks = indexView("rate blocks", blocks);
  share.gather = gatherListsFromSlots(slotsPerOwnedNode);
  share.dissipating = indexView("rate dissipating elements", dissipating);
  share.nodes = indexView("rate nodes", nodes);
  return share;
}

}  // namespace

ElementRates splitElementsByRate(const Discretization& mesh, const Kokkos::View<const char*, MemSpace>& fastNodes) {
  const auto elementNodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementNodes());
  const auto fastHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fastNodes);
  const std::vector<char> nodeFast(fastHost.data(), fastHost.data() + fastHost.extent(0));
  std::vector<int> fastCorners(mesh.numLocalElements());
  for (size_t e = 0; e < fastCorners.size(); ++e)
    for (int a = 0; a < 3; ++a) fastCorners[e] += nodeFast[elementNodes(e, a)] != 0;
  std::vector<char> slowElements(fastCorners.size());
  for (size_t e = 0; e < fastCorners.size(); ++e) slowElements[e] = fastCorners[e] < 3;
  return {rateShare(mesh, nodeFast, fastCorners, true), rateShare(mesh, nodeFast, fastCorners, false),
          std::move(slowElements)};
}

}  // namespace fracas::elasticity
