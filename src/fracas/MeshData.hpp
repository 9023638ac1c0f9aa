#pragma once
// The whole mesh as read or generated, before partitioning: every rank holds a copy (2-D meshes of a few
// million triangles fit comfortably), and the Discretization keeps only its part of it afterwards.
#include <array>
#include <map>
#include <string>
#include <vector>

namespace fracas {

using Edge = std::array<long long, 2>;

// One cohesive interface: an edge shared by two triangles that do not share its nodes (a damage zone's joint).
// nodesA[k] and nodesB[k] sit at the same point (k = 0, 1), nodesA in element A's counter-clockwise order (so the
// outward normal of A is the right-hand normal of nodesA[0] -> nodesA[1]). elementA < elementB.
struct InterfaceEdge {
  long long elementA, elementB;
  std::array<long long, 2> nodesA, nodesB;
  std::string line;    // the name of the mesh line this edge lies on (a fault), empty if none
  bool fault = false;  // claimed by a fault on `line` (friction only); the damage zone leaves it alone
};

struct MeshData {
  std::vector<std::array<double, 2>> nodes;        // coordinates [m], index = global node id
  std::vector<std::array<long long, 3>> triangles;  // counter-clockwise node ids, index = global element id
  // Named sets of edges: the outer boundary pieces ("left", "right", "bottom", "top" for generated
  // rectangles; physical-group names for files) and the embedded lines that later carry faults.
  std::map<std::string, std::vector<Edge>> boundaries;
  std::map<std::string, std::vector<Edge>> lines;
  // Node pairs that must live on the same rank (the two sides of a split fault node): the second node of each
  // pair is owned by the owner of the first.
  std::vector<Edge> tiedNodes;
  // Element pairs coupled through an interface (cohesive joints of a damage zone): a rank that keeps one element
  // for an owned node keeps the other too, so interface forces are summed on the owner like element forces.
  std::vector<Edge> coupledElements;
  // The cohesive interfaces of the damage zone, ordered by (elementA, elementB).
  std::vector<InterfaceEdge> interfaces;
};

// The centroid of triangle t: every test of "which elements lie where" (damage zone, damping layer, memory order)
// uses this one, so they agree on the elements near a boundary.
inline std::array<double, 2> centroid(const MeshData& mesh, size_t t) {
  double x = 0.0, y = 0.0;
  for (long long n : mesh.triangles[t]) x += mesh.nodes[n][0], y += mesh.nodes[n][1];
  return {x / 3, y / 3};
}

// The signed area of triangle t (> 0 counter-clockwise) [m^2].
inline double signedArea(const MeshData& mesh, size_t t) {
  const auto& v = mesh.triangles[t];
  const auto &a = mesh.nodes[v[0]], &b = mesh.nodes[v[1]], &c = mesh.nodes[v[2]];
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

}  // namespace fracas
