#include "fracas/mesh/Partition.hpp"

#include "fracas/Errors.hpp"

#include <metis.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>

namespace fracas {

namespace {

constexpr idx_t metisSeed = 20240601;  // any fixed value: it makes METIS's randomised steps repeatable

std::string metisStatus(int status) {
  switch (status) {
    case METIS_ERROR_INPUT: return "erroneous input";
    case METIS_ERROR_MEMORY: return "out of memory";
    default: return "error code " + std::to_string(status);
  }
}

// Elements are neighbours when they share an edge, or when a cohesive interface joins them: the damage zone's
// elements share no nodes, and a graph without its interfaces would let METIS scatter the zone over the parts
// (39 % of the paper-size scene's interfaces were cut, each computed by both ranks).
struct DualGraph {
  std::vector<long long> offsets, adjacency;  // CSR
};

DualGraph dualGraph(const MeshData& mesh) {
  const size_t elements = mesh.triangles.size();
  std::vector<std::array<long long, 3>> sides;  // (smaller node, larger node, element)
  sides.reserve(3 * elements);
  for (size_t e = 0; e < elements; ++e)
    for (int k = 0; k < 3; ++k) {
      const long long a = mesh.triangles[e][k], b = mesh.triangles[e][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), static_cast<long long>(e)});
    }
  std::sort(sides.begin(), sides.end());
  std::vector<std::vector<long long>> neighbours(elements);
  for (size_t i = 0; i + 1 < sides.size(); ++i)
    if (sides[i][0] == sides[i + 1][0] && sides[i][1] == sides[i + 1][1] && sides[i][2] != sides[i + 1][2]) {
      neighbours[sides[i][2]].push_back(sides[i + 1][2]);
      neighbours[sides[i + 1][2]].push_back(sides[i][2]);
    }
  for (const auto& edge : mesh.interfaces)
    if (edge.elementA != edge.elementB) {
      neighbours.at(edge.elementA).push_back(edge.elementB);
      neighbours.at(edge.elementB).push_back(edge.elementA);
    }
  DualGraph graph;
  graph.offsets.push_back(0);
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    graph.adjacency.insert(graph.adjacency.end(), list.begin(), list.end());
    graph.offsets.push_back(static_cast<long long>(graph.adjacency.size()));
  }
  return graph;
}

}  // namespace

std::vector<int> partitionElements(const MeshData& mesh, int parts) {
  const long long elements = static_cast<long long>(mesh.triangles.size());
  if (parts < 1) throw RunError("partitionElements: " + std::to_string(parts) + " parts requested");
  if (parts == 1) return std::vector<int>(elements, 0);
  if (elements < parts) {
    throw InputError("the mesh has " + std::to_string(elements) + " elements, too few for " + std::to_string(parts) +
                     " ranks");
  }
  // METIS indexes the connectivity array with idx_t: 3 entries per element must fit.
  constexpr long long idxMax = std::numeric_limits<idx_t>::max();
  const long long nodes = static_cast<long long>(mesh.nodes.size());
  if (3 * elements > idxMax || nodes > idxMax) {
    throw RunError("the mesh (" + std::to_string(elements) + " elements, " + std::to_string(nodes) +
                   " nodes) is too large for METIS's " + std::to_string(8 * sizeof(idx_t)) + "-bit indices");
  }
  for (long long e = 0; e < elements; ++e)
    for (int k = 0; k < 3; ++k) {
      const long long node = mesh.triangles[e][k];
      if (node < 0 || node >= nodes) {
        throw RunError("partitionElements: element " + std::to_string(e) + " refers to missing node " +
                       std::to_string(node));
      }
    }
  const DualGraph graph = dualGraph(mesh);
  if (graph.adjacency.size() > static_cast<size_t>(idxMax))
    throw RunError("the mesh's dual graph is too large for METIS's " + std::to_string(8 * sizeof(idx_t)) + "-bit indices");

  // Work per element: 1, plus the interfaces it computes as their element A, each about four elements' worth (the
  // interface kernel against the element kernel, bench_damage), so a damage zone is spread over the ranks too.
  constexpr idx_t interfaceWeight = 4;
  std::vector<idx_t> work(elements, 1);
  for (const auto& edge : mesh.interfaces) work.at(edge.elementA) += interfaceWeight;

  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = metisSeed;
  options[METIS_OPTION_NUMBERING] = 0;
  idx_t nv = static_cast<idx_t>(elements), constraints = 1, nparts = parts, edgeCut = 0;
  std::vector<idx_t> offsets(graph.offsets.begin(), graph.offsets.end());
  std::vector<idx_t> adjacency(graph.adjacency.begin(), graph.adjacency.end());
  std::vector<idx_t> elementPart(elements);
  const int status = METIS_PartGraphKway(&nv, &constraints, offsets.data(), adjacency.data(), work.data(), nullptr,
                                         nullptr, &nparts, nullptr, nullptr, options, &edgeCut, elementPart.data());
  if (status != METIS_OK) {
    throw RunError("METIS could not partition the mesh into " + std::to_string(parts) +
                   " parts: " + metisStatus(status));
  }
  // An empty part would leave a rank without elements, which the rest of Fracas does not expect.
  std::vector<long long> sizes(parts, 0);
  for (idx_t p : elementPart) ++sizes[p];
  for (int p = 0; p < parts; ++p) {
    if (sizes[p] == 0) {
      throw InputError("METIS left part " + std::to_string(p) + " of " + std::to_string(parts) +
                       " empty: the mesh (" + std::to_string(elements) + " elements) is too small for that many ranks");
    }
  }
  return std::vector<int>(elementPart.begin(), elementPart.end());
}

}  // namespace fracas
