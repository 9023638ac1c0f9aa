#pragma once
// Source = file: any mesh file gmsh reads (.msh 2 and 4 among others). The 2-D elements must be 3-node
// triangles. Each 1-D physical group becomes a named edge set: a boundary if all its edges are on the outer
// boundary (sides of exactly one triangle), a line otherwise. Its name is the group's name, or its number
// when unnamed. A group that forms one path or loop is put in path order, in the direction of its first
// edge in the file; other groups keep the file's order.
#include "fracas/MeshData.hpp"

#include <string>

namespace fracas::mesh {

MeshData readMeshFile(const std::string& path);

}  // namespace fracas::mesh
