#include "fracas/mesh/MeshRealization.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fracas {

namespace {

// SplitMix64: a small generator whose output is fixed by its definition, unlike std:: distributions.
struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

}  // namespace

void perturbFreeNodes(MeshData& mesh, uint64_t seed, double amplitude) {
  const size_t n = mesh.nodes.size();
  std::vector<char> fixed(n, 0);
  for (const auto* sets : {&mesh.boundaries, &mesh.lines})
    for (const auto& [name, edges] : *sets)
      for (const auto& e : edges) fixed[e[0]] = fixed[e[1]] = 1;
  std::vector<std::vector<size_t>> around(n);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (long long v : mesh.triangles[t]) around[v].push_back(t);
  SplitMix64 random{seed};
  for (size_t v = 0; v < n; ++v) {
    // Draw for every node, fixed or not, so that one node's fate never shifts the others' offsets.
    const double radius = amplitude * random.unit(), angle = 6.283185307179586 * random.unit();
    if (fixed[v] || around[v].empty()) continue;
    double shortest = INFINITY;
    std::vector<double> before;
    for (size_t t : around[v]) {
      before.push_back(signedArea(mesh, t));
      for (long long w : mesh.triangles[t])
        if (w != static_cast<long long>(v))
          shortest = std::min(shortest, std::hypot(mesh.nodes[w][0] - mesh.nodes[v][0],
                                                   mesh.nodes[w][1] - mesh.nodes[v][1]));
    }
    const auto home = mesh.nodes[v];
    double scale = radius * shortest;
    for (int attempt = 0; attempt < 4; ++attempt, scale *= 0.5) {
      mesh.nodes[v] = {home[0] + scale * std::cos(angle), home[1] + scale * std::sin(angle)};
      bool fine = true;
      for (size_t k = 0; k < around[v].size() && fine; ++k)
        fine = signedArea(mesh, around[v][k]) > before[k] / 3.0;
      if (fine) break;
      mesh.nodes[v] = home;
    }
  }
}

}  // namespace fracas
