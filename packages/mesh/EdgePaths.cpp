#include "fracas/mesh/EdgePaths.hpp"

#include <algorithm>
#include <map>

namespace fracas::mesh {

namespace {

using Incidence = std::map<long long, std::vector<size_t>>;  // node -> edges touching it

// A simple path or loop has no node with more than two edges (and no edge from a node to itself).
std::optional<Incidence> incidenceIfSimple(const std::vector<Edge>& edges) {
  Incidence touching;
  for (size_t e = 0; e < edges.size(); ++e) {
    if (edges[e][0] == edges[e][1]) return std::nullopt;
    for (long long node : edges[e]) {
      auto& list = touching[node];
      list.push_back(e);
      if (list.size() > 2) return std::nullopt;
    }
  }
  return touching;
}

// Walks from `start`, taking `first` as the first edge; nullopt unless every edge is visited exactly once.
std::optional<std::vector<Edge>> walk(const std::vector<Edge>& edges, const Incidence& touching, long long start,
                                      size_t first) {
  std::vector<bool> used(edges.size(), false);
  std::vector<Edge> path;
  long long node = start;
  size_t next = first;
  while (true) {
    used[next] = true;
    const Edge& e = edges[next];
    const long long other = e[0] == node ? e[1] : e[0];
    path.push_back({node, other});
    node = other;
    const auto& around = touching.at(node);
    const auto unused = std::find_if(around.begin(), around.end(), [&](size_t i) { return !used[i]; });
    if (unused == around.end()) break;
    next = *unused;
  }
  if (path.size() != edges.size()) return std::nullopt;
  return path;
}

}  // namespace

std::optional<std::vector<Edge>> pathFrom(const std::vector<Edge>& edges, long long start) {
  const auto touching = incidenceIfSimple(edges);
  if (!touching || edges.empty()) return std::nullopt;
  const auto at = touching->find(start);
  if (at == touching->end() || at->second.size() != 1) return std::nullopt;
  return walk(edges, *touching, start, at->second.front());
}

std::optional<std::vector<Edge>> pathAlongFirstEdge(const std::vector<Edge>& edges) {
  const auto touching = incidenceIfSimple(edges);
  if (!touching || edges.empty()) return std::nullopt;
  std::vector<long long> ends;
  for (const auto& [node, around] : *touching) {
    if (around.size() == 1) ends.push_back(node);
  }
  if (ends.empty()) return walk(edges, *touching, edges[0][0], 0);  // a loop
  if (ends.size() != 2) return std::nullopt;
  auto path = pathFrom(edges, ends[0]);
  if (!path) return std::nullopt;
  const bool firstKeepsDirection = std::find(path->begin(), path->end(), edges[0]) != path->end();
  if (!firstKeepsDirection) {
    std::reverse(path->begin(), path->end());
    for (auto& e : *path) std::swap(e[0], e[1]);
  }
  return path;
}

}  // namespace fracas::mesh
