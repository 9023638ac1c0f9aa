#include "fracas/mesh/MeshQuality.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/PointText.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fracas {

namespace {

std::string elementText(const MeshData& mesh, size_t e) {
  std::string text = "element " + std::to_string(e) + " (nodes";
  for (long long n : mesh.triangles[e]) text += " " + std::to_string(n) + " " + mesh::pointText(mesh.nodes[n]);
  return text + ")";
}

void requireNodesExist(const MeshData& mesh) {
  const long long n = static_cast<long long>(mesh.nodes.size());
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    for (long long node : mesh.triangles[e]) {
      if (node < 0 || node >= n) {
        throw InputError("mesh element " + std::to_string(e) + " refers to node " + std::to_string(node) +
                         ", which does not exist (the mesh has " + std::to_string(n) + " nodes)");
      }
    }
  }
}

}  // namespace

MeshQuality checkMesh(const MeshData& mesh) {
  if (mesh.triangles.empty()) throw InputError("the mesh has no triangles");
  requireNodesExist(mesh);
  constexpr double big = std::numeric_limits<double>::max();
  MeshQuality q{};
  q.elements = static_cast<long long>(mesh.triangles.size());
  q.nodes = static_cast<long long>(mesh.nodes.size());
  q.minQuality = q.minEdge = q.minAltitude = big;
  long long degenerate = 0, inverted = 0;
  std::vector<double> altitudes;
  altitudes.reserve(mesh.triangles.size());
  size_t firstBad = 0;
  bool firstBadInverted = false;
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto& t = mesh.triangles[e];
    const double area = signedArea(mesh, e);
    double squares[3];
    for (int k = 0; k < 3; ++k) {
      const auto &p = mesh.nodes[t[k]], &r = mesh.nodes[t[(k + 1) % 3]];
      squares[k] = (r[0] - p[0]) * (r[0] - p[0]) + (r[1] - p[1]) * (r[1] - p[1]);
    }
    const double longest2 = std::max({squares[0], squares[1], squares[2]});
    // Written so that NaN coordinates count as degenerate.
    const bool isDegenerate = !(std::abs(area) > 1e-12 * longest2);
    if (isDegenerate || area < 0) {
      if (degenerate + inverted == 0) {
        firstBad = e;
        firstBadInverted = !isDegenerate;
      }
      ++(isDegenerate ? degenerate : inverted);
      continue;
    }
    const double shortest2 = std::min({squares[0], squares[1], squares[2]});
    const double quality = 4 * std::sqrt(3.0) * area / (squares[0] + squares[1] + squares[2]);
    if (quality < q.minQuality) {
      q.minQuality = quality;
      q.worstElement = static_cast<long long>(e);
      q.worstCentroid = centroid(mesh, e);
    }
    q.minEdge = std::min(q.minEdge, std::sqrt(shortest2));
    q.maxEdge = std::max(q.maxEdge, std::sqrt(longest2));
    const double altitude = 2 * area / std::sqrt(longest2);
    q.minAltitude = std::min(q.minAltitude, altitude);
    altitudes.push_back(altitude);
    q.area += area;
  }
  if (!altitudes.empty()) {
    auto middle = altitudes.begin() + static_cast<long>(altitudes.size() / 2);
    std::nth_element(altitudes.begin(), middle, altitudes.end());
    q.medianAltitude = *middle;
  }
  if (degenerate + inverted > 0) {
    std::string msg = "bad mesh: " + elementText(mesh, firstBad) + " is " +
                      (firstBadInverted ? "inverted (clockwise)" : "degenerate (zero area)");
    msg += "; " + std::to_string(degenerate) + " degenerate and " + std::to_string(inverted) +
           " inverted elements of " + std::to_string(mesh.triangles.size());
    throw InputError(msg);
  }
  return q;
}

}  // namespace fracas
