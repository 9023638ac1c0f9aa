#pragma once
// The current gmsh model's mesh as MeshData: compact node ids in gmsh's node tag order (only nodes of
// triangles), the triangles of every surface made counter-clockwise, and the edges of given curves.
// Call inside GmshSession::run, after the model is meshed or read.
#include "fracas/MeshData.hpp"

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace fracas::mesh {

class GmshMesh {
 public:
  // Reads nodes and triangles; `what` names the mesh in error messages (e.g. "mesh file 'a.msh'").
  explicit GmshMesh(const std::string& what);

  MeshData& data() { return mesh_; }
  // The 2-node line elements of a curve, in compact node ids, as gmsh lists them.
  std::vector<Edge> curveEdges(int curveTag) const;
  // The node at a geometry point.
  long long pointNode(int pointTag) const;

 private:
  long long nodeId(std::size_t gmshTag, const std::string& where) const;

  std::string what_;
  MeshData mesh_;
  std::unordered_map<std::size_t, long long> ids_;  // gmsh node tag -> compact id
};

}  // namespace fracas::mesh
