#pragma once
// The whole mesh as read or generated, before partitioning: every rank holds a copy (2-D meshes of a few
// million triangles fit comfortably), and the Discretization keeps only its part of it afterwards.
#include <array>
#include <map>
#include <string>
#include <vector>

namespace fracas {

using Edge = std::array<long long, 2>;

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
};

}  // namespace fracas
