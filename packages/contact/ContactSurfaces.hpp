#pragma once
// What the contact search may touch, built from the whole mesh and replicated on every rank: the candidate
// triangles (those with a face on a contact surface), their nodes, and the faces. A boundary face is in the
// search from the start; an interface face (a damage-zone joint or a fault inside the zone) joins once its
// interface holds no cohesion (ContactModule activates it).
//
// Nodes that start at one point (the split nodes of an interface vertex) are twins: node q and a triangle with
// q's twin among its corners are left to their fixed interface pair while the two are within the vertex's
// hand-over radius (half its shortest interface edge); beyond it the pair lets go and the search takes over, so
// the two never act at once.
#include "fracas/MeshData.hpp"

#include <array>
#include <map>
#include <vector>

namespace fracas::contact {

struct ContactNode {
  long long gid;
  std::array<double, 2> reference;
  long long body;            // boundary surface s: -1 - s; an interface node: its first face's element
  double twinRadius = 0.0;   // hand-over radius at its vertex [m]; 0: not an interface vertex
  double length = 0.0;       // its share of its faces' length (half of each) [m]; 0: no face (not a slave)
  double stiffness = 0.0;    // p / h per unit length [Pa/m], h the mean length of its faces
  double penalty = 0.0;      // p [Pa], of its stiffest face
};

struct ContactTriangle {
  std::array<int, 3> nodes;   // counter-clockwise, indices into nodes()
  long long body;
  std::array<int, 3> faces;   // the face on side j (nodes j, j + 1), -1: none
};

struct ContactFace {
  int triangle, side;
  int set;                 // -1: a boundary (always searched); else the interface set it belongs to
  long long interface;     // global interface index within the set
};

class ContactSurfaces {
 public:
  // The edges of boundary surface `surface`, oriented by their triangles.
  void addBoundary(const MeshData& mesh, const std::vector<Edge>& edges, int surface, double penalty);
  // Both faces of each interface of set `set` (interfaces[g]: global interface g).
  void addInterfaces(const MeshData& mesh, const std::vector<InterfaceEdge>& interfaces, int set, double penalty);
  // After the additions: node lengths and stiffnesses, twin radii, the largest edge.
  void finish();

  const std::vector<ContactNode>& nodes() const { return nodes_; }
  const std::vector<ContactTriangle>& triangles() const { return triangles_; }
  const std::vector<ContactFace>& faces() const { return faces_; }
  double largestEdge() const { return largestEdge_; }
  // Hand-over radius at a reference point (an interface vertex), 0 elsewhere.
  double twinRadiusAt(const std::array<double, 2>& point) const;
  // Index of the face of set `set`, interface g, side 0 (A) or 1 (B).
  int interfaceFace(int set, long long g, int side) const { return interfaceFaces_.at({set, g})[side]; }

 private:
  int nodeIndex(const MeshData& mesh, long long gid, long long body);
  int triangleIndex(const MeshData& mesh, long long element, long long body);
  int addFace(const MeshData& mesh, long long element, long long a, long long b, int set, long long interface,
              long long body, double penalty);

  std::vector<ContactNode> nodes_;
  std::vector<ContactTriangle> triangles_;
  std::vector<ContactFace> faces_;
  std::vector<double> facePenalty_;
  std::map<long long, int> nodeOf_, triangleOf_;
  std::map<std::pair<int, long long>, std::array<int, 2>> interfaceFaces_;
  std::map<std::array<double, 2>, double> vertexRadius_;
  std::map<std::pair<long long, long long>, long long> elementOfEdge_;  // (min, max node) -> element
  double largestEdge_ = 0.0;
};

}  // namespace fracas::contact
