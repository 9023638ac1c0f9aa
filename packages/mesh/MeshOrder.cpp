#include "fracas/mesh/MeshOrder.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace fracas {

namespace {

// The bits of x (16 of them) spread to the even bits of the result.
uint32_t spread(uint32_t x) {
  x &= 0xffff;
  x = (x | (x << 8)) & 0x00ff00ff;
  x = (x | (x << 4)) & 0x0f0f0f0f;
  x = (x | (x << 2)) & 0x33333333;
  x = (x | (x << 1)) & 0x55555555;
  return x;
}

// The variance of the points' coordinate c.
double spreadAlong(const std::vector<std::array<double, 2>>& points, int c) {
  double mean = 0.0, square = 0.0;
  for (const auto& p : points) mean += p[c];
  mean /= static_cast<double>(points.size());
  for (const auto& p : points) square += (p[c] - mean) * (p[c] - mean);
  return square / static_cast<double>(points.size());
}

}  // namespace

void orderElementsAlongCurve(MeshData& mesh) {
  const size_t n = mesh.triangles.size();
  if (n == 0) return;
  std::vector<std::array<double, 2>> centre(n);
  for (size_t t = 0; t < n; ++t) centre[t] = centroid(mesh, t);
  std::array<double, 2> low = centre[0], high = low;
  for (const auto& p : centre)
    for (int c = 0; c < 2; ++c) {
      low[c] = std::min(low[c], p[c]);
      high[c] = std::max(high[c], p[c]);
    }
  // The axis along which the elements spread most (the larger variance of their centroids; x on a tie) takes the
  // curve's top bit, so that its first cut crosses that axis, as recursive bisection cuts: a contiguous share of
  // the order (a thread's elements, interfaces and nodes) is then compact, with a short seam to the next share.
  // A fault along x with its refined zone is thus cut once across, not along its whole length, where every fault
  // interface and its nodes would fall to two threads, which pay for each cache line they both touch.
  const int top = spreadAlong(centre, 0) >= spreadAlong(centre, 1) ? 0 : 1;
  std::vector<uint32_t> key(n);
  for (size_t t = 0; t < n; ++t) {
    uint32_t cell[2];
    for (int c = 0; c < 2; ++c) {
      const double span = high[c] > low[c] ? high[c] - low[c] : 1.0;
      cell[c] = static_cast<uint32_t>(std::min(65535.0, (centre[t][c] - low[c]) / span * 65536.0));
    }
    key[t] = spread(cell[1 - top]) | (spread(cell[top]) << 1);
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  std::vector<std::array<long long, 3>> triangles(n);
  for (size_t k = 0; k < n; ++k) triangles[k] = mesh.triangles[order[k]];
  mesh.triangles = std::move(triangles);
}

void renumberNodesByFirstUse(MeshData& mesh) {
  const long long n = static_cast<long long>(mesh.nodes.size());
  std::vector<long long> newId(n, -1);
  long long next = 0;
  for (const auto& t : mesh.triangles)
    for (long long v : t)
      if (newId[v] < 0) newId[v] = next++;
  for (long long v = 0; v < n; ++v)
    if (newId[v] < 0) newId[v] = next++;

  std::vector<std::array<double, 2>> nodes(n);
  for (long long v = 0; v < n; ++v) nodes[newId[v]] = mesh.nodes[v];
  mesh.nodes = std::move(nodes);
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = newId[v];
  auto renumber = [&](std::vector<Edge>& edges) {
    for (auto& e : edges)
      for (auto& v : e) v = newId[v];
  };
  for (auto& [name, edges] : mesh.boundaries) renumber(edges);
  for (auto& [name, edges] : mesh.lines) renumber(edges);
  renumber(mesh.tiedNodes);
  for (auto& i : mesh.interfaces)
    for (int k = 0; k < 2; ++k) {
      i.nodesA[k] = newId[i.nodesA[k]];
      i.nodesB[k] = newId[i.nodesB[k]];
    }
}

}  // namespace fracas
