#include "fracas/contact/ContactSurfaces.hpp"


#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fracas::contact {

int ContactSurfaces::nodeIndex(const MeshData& mesh, long long gid, long long body) {
  auto [it, inserted] = nodeOf_.try_emplace(gid, static_cast<int>(nodes_.size()));
  if (inserted) nodes_.push_back({gid, mesh.nodes.at(gid), body});
  return it->second;
}

int ContactSurfaces::triangleIndex(const MeshData& mesh, long long element, long long body) {
  auto [it, inserted] = triangleOf_.try_emplace(element, static_cast<int>(triangles_.size()));
  if (inserted) {
    const auto& t = mesh.triangles.at(element);
    ContactTriangle tri{{}, body, {-1, -1, -1}};
    for (int c = 0; c < 3; ++c) tri.nodes[c] = nodeIndex(mesh, t[c], body);
    triangles_.push_back(tri);
  }
  return it->second;
}

int ContactSurfaces::addFace(const MeshData& mesh, long long element, long long a, long long b, int set,
                             long long interface, long long body, double penalty) {
  const int t = triangleIndex(mesh, element, body);
  const auto& tri = mesh.triangles[element];
  int side = 0;
  while (side < 3 && !((tri[side] == a && tri[(side + 1) % 3] == b) || (tri[side] == b && tri[(side + 1) % 3] == a)))
    ++side;
  if (side == 3) throw std::logic_error("a contact face is not a side of its triangle");
  if (triangles_[t].faces[side] >= 0) return triangles_[t].faces[side];  // two boundaries share it
  const int f = static_cast<int>(faces_.size());
  faces_.push_back({t, side, set, interface});
  facePenalty_.push_back(penalty);
  triangles_[t].faces[side] = f;
  return f;
}

void ContactSurfaces::addBoundary(const MeshData& mesh, const std::vector<Edge>& edges, int surface, double penalty) {
  // The triangle of each boundary edge: the one that has it as a side (built once for all surfaces).
  auto& elementOfEdge = elementOfEdge_;
  if (elementOfEdge.empty())
    for (size_t e = 0; e < mesh.triangles.size(); ++e)
      for (int c = 0; c < 3; ++c) {
        const long long a = mesh.triangles[e][c], b = mesh.triangles[e][(c + 1) % 3];
        elementOfEdge[{std::min(a, b), std::max(a, b)}] = static_cast<long long>(e);
      }
  const long long body = -1 - surface;
  for (const auto& edge : edges) {
    const long long element = elementOfEdge.at({std::min(edge[0], edge[1]), std::max(edge[0], edge[1])});
    addFace(mesh, element, edge[0], edge[1], -1, -1, body, penalty);
  }
}

void ContactSurfaces::addInterfaces(const MeshData& mesh, const std::vector<InterfaceEdge>& interfaces, int set,
                                    double penalty) {
  for (size_t g = 0; g < interfaces.size(); ++g) {
    const auto& e = interfaces[g];
    const int fa = addFace(mesh, e.elementA, e.nodesA[0], e.nodesA[1], set, static_cast<long long>(g), e.elementA,
                           penalty);
    const int fb = addFace(mesh, e.elementB, e.nodesB[0], e.nodesB[1], set, static_cast<long long>(g), e.elementB,
                           penalty);
    interfaceFaces_[{set, static_cast<long long>(g)}] = {fa, fb};
    const auto& p = mesh.nodes[e.nodesA[0]];
    const auto& q = mesh.nodes[e.nodesA[1]];
    const double h = std::hypot(q[0] - p[0], q[1] - p[1]);
    for (const auto& v : {p, q}) {
      auto [it, inserted] = vertexRadius_.try_emplace(v, 0.5 * h);
      if (!inserted) it->second = std::min(it->second, 0.5 * h);
    }
  }
}

void ContactSurfaces::finish() {
  std::vector<double> faceLength(nodes_.size(), 0.0);
  std::vector<int> faceCount(nodes_.size(), 0);
  for (size_t f = 0; f < faces_.size(); ++f) {
    const auto& tri = triangles_[faces_[f].triangle];
    const int a = tri.nodes[faces_[f].side], b = tri.nodes[(faces_[f].side + 1) % 3];
    const double h = std::hypot(nodes_[b].reference[0] - nodes_[a].reference[0],
                                nodes_[b].reference[1] - nodes_[a].reference[1]);
    for (int n : {a, b}) {
      faceLength[n] += h;
      ++faceCount[n];
      nodes_[n].penalty = std::max(nodes_[n].penalty, facePenalty_[f]);
    }
  }
  for (size_t n = 0; n < nodes_.size(); ++n) {
    auto& node = nodes_[n];
    node.length = 0.5 * faceLength[n];
    node.stiffness = faceCount[n] > 0 ? node.penalty / (faceLength[n] / faceCount[n]) : 0.0;
    node.twinRadius = twinRadiusAt(node.reference);
  }
  for (const auto& tri : triangles_)
    for (int c = 0; c < 3; ++c) {
      const auto& a = nodes_[tri.nodes[c]].reference;
      const auto& b = nodes_[tri.nodes[(c + 1) % 3]].reference;
      largestEdge_ = std::max(largestEdge_, std::hypot(b[0] - a[0], b[1] - a[1]));
    }
}

double ContactSurfaces::twinRadiusAt(const std::array<double, 2>& point) const {
  const auto it = vertexRadius_.find(point);
  return it == vertexRadius_.end() ? 0.0 : it->second;
}

}  // namespace fracas::contact
