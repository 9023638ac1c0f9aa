#include "fracas/mesh/Partition.hpp"

#include "fracas/Errors.hpp"

#include <metis.h>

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
  std::vector<idx_t> offsets(elements + 1), connectivity(3 * elements);
  for (long long e = 0; e < elements; ++e) {
    offsets[e] = static_cast<idx_t>(3 * e);
    for (int k = 0; k < 3; ++k) {
      const long long node = mesh.triangles[e][k];
      if (node < 0 || node >= nodes) {
        throw RunError("partitionElements: element " + std::to_string(e) + " refers to missing node " +
                       std::to_string(node));
      }
      connectivity[3 * e + k] = static_cast<idx_t>(node);
    }
  }
  offsets[elements] = static_cast<idx_t>(3 * elements);

  // Work per element: 1, plus the interfaces it computes as their element A, each about four elements' worth (the
  // interface kernel against the element kernel, bench_damage), so a damage zone is spread over the ranks too.
  constexpr idx_t interfaceWeight = 4;
  std::vector<idx_t> work(elements, 1);
  for (const auto& edge : mesh.interfaces) work.at(edge.elementA) += interfaceWeight;

  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = metisSeed;
  options[METIS_OPTION_NUMBERING] = 0;
  idx_t ne = static_cast<idx_t>(elements), nn = static_cast<idx_t>(nodes);
  idx_t ncommon = 2;  // neighbours share an edge
  idx_t nparts = parts, edgeCut = 0;
  std::vector<idx_t> elementPart(elements), nodePart(nodes);
  const int status = METIS_PartMeshDual(&ne, &nn, offsets.data(), connectivity.data(), work.data(), nullptr, &ncommon,
                                        &nparts, nullptr, options, &edgeCut, elementPart.data(), nodePart.data());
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
