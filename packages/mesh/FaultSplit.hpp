#pragma once
// Cutting the mesh along a fault line: the two sides get distinct nodes so that they can slip relative to each
// other, while fault tips inside the domain stay joined (slip vanishes there).
#include "fracas/MeshData.hpp"

#include <string>
#include <vector>

namespace fracas {

struct SplitLine {
  std::vector<long long> plus;   // the line's nodes in order (first point to last): the plus-side node ids
  std::vector<long long> minus;  // the minus-side node id at each; equal to plus[i] where the node is not split
};

// Splits the mesh along line `lineName` (a key of mesh.lines): every node of the line gets a duplicate used by
// the triangles on the line's right-hand (minus) side, i.e. opposite to the left normal of the line direction;
// the left (plus) side keeps the original ids. A line end strictly inside the domain (a fault tip) is NOT split
// (the two sides stay joined there, so slip vanishes at the tip); a line end on the outer boundary IS split.
// New nodes are appended to mesh.nodes (same coordinates) in line order. Triangles on the minus side are
// renumbered to use the new nodes; boundary edge sets in mesh.boundaries that contain a split node are updated
// so each boundary edge uses the nodes of the triangle it belongs to (a boundary the line crosses is therefore
// no longer connected in order at the crossing). Edges of the other lines are updated the same way, so another
// line can be split afterwards; mesh.lines[lineName] keeps the plus-side ids.
// Throws InputError naming the line if it does not exist, if it is not a simple path of mesh edges, or if the
// triangles around a node to split do not fall into exactly two sides (e.g. the line runs along the boundary).
SplitLine splitAlongLine(MeshData& mesh, const std::string& lineName);

}  // namespace fracas
