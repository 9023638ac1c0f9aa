#pragma once
// The damage zone: inside it every element edge is a potential failure plane (a cohesive interface), so the
// triangles there do not share nodes; outside, the mesh stays a continuum. See docs/physics.md.
#include "fracas/MeshData.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace fracas {

// The interfaces are InterfaceEdge (fracas/MeshData.hpp).
struct DamageZone {
  std::vector<char> inside;               // per triangle: 1 if in the damage zone
  std::vector<InterfaceEdge> interfaces;  // ordered by (min element, max element)
};

// Gives every triangle whose centroid satisfies `inZone` its own copy of each of its nodes, so no two inside
// triangles share a node; triangles outside keep sharing the original nodes (the continuum), and an inside
// triangle next to an outside one is joined to it by an interface (the two regions meet conformingly). A node used
// only by inside triangles keeps its original id for the first of them (lowest triangle index) and the others get
// new ids appended to mesh.nodes (same coordinates, in triangle order then corner order), so the node count grows
// only as needed. Updates mesh.triangles, the boundary edge sets (each boundary edge uses the ids of its triangle,
// as in FaultSplit) and the line edge sets (each line edge uses the ids of the triangle on its left, the side its
// left normal points to; the one on its right if there is none). Edges on a mesh line become interfaces with
// `line` set (the first name in map order if lines overlap). Edges of the outer boundary are not interfaces.
// Must be called before any fault split: throws std::logic_error if mesh.tiedNodes is not empty. Throws
// InputError if an edge of a boundary or line set is not a side of any triangle. Deterministic.
DamageZone splitDamageZone(MeshData& mesh, const std::function<bool(double x, double y)>& inZone);

// Convenience predicates for the scene's zone shapes.
// Distance to any segment (mesh edge) of the named lines <= halfWidth. Throws InputError for an unknown line or a
// negative or non-finite halfWidth.
std::function<bool(double, double)> bandAroundLines(const MeshData& mesh, const std::vector<std::string>& lines,
                                                    double halfWidth);
// Inside the closed polygon (vertices in order, last joined to first) by the even-odd rule. Throws InputError for
// fewer than 3 vertices.
std::function<bool(double, double)> insidePolygon(const std::vector<std::array<double, 2>>& polygon);

}  // namespace fracas
