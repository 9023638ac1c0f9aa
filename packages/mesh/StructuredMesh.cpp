#include "fracas/mesh/StructuredMesh.hpp"

namespace fracas::mesh {

MeshData structuredMesh(const StructuredSettings& s) {
  const long long nx = s.cellsX, ny = s.cellsY;
  const Rectangle& d = s.domain;
  const auto node = [nx](long long i, long long j) { return j * (nx + 1) + i; };
  MeshData mesh;
  mesh.nodes.reserve((nx + 1) * (ny + 1));
  for (long long j = 0; j <= ny; ++j) {
    // Sides exactly at the given coordinates, not at an accumulated sum of cell sizes.
    const double y = j == ny ? d.yMax : d.yMin + d.height() * j / ny;
    for (long long i = 0; i <= nx; ++i) {
      const double x = i == nx ? d.xMax : d.xMin + d.width() * i / nx;
      mesh.nodes.push_back({x, y});
    }
  }
  mesh.triangles.reserve(2 * nx * ny);
  for (long long j = 0; j < ny; ++j) {
    for (long long i = 0; i < nx; ++i) {
      const long long a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), e = node(i, j + 1);
      if ((i + j) % 2 == 0) {  // diagonal a-c
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, e});
      } else {  // diagonal b-e
        mesh.triangles.push_back({a, b, e});
        mesh.triangles.push_back({b, c, e});
      }
    }
  }
  auto& bottomEdges = mesh.boundaries["bottom"];
  auto& topEdges = mesh.boundaries["top"];
  for (long long i = 0; i < nx; ++i) {
    bottomEdges.push_back({node(i, 0), node(i + 1, 0)});
    topEdges.push_back({node(i, ny), node(i + 1, ny)});
  }
  auto& leftEdges = mesh.boundaries["left"];
  auto& rightEdges = mesh.boundaries["right"];
  for (long long j = 0; j < ny; ++j) {
    leftEdges.push_back({node(0, j), node(0, j + 1)});
    rightEdges.push_back({node(nx, j), node(nx, j + 1)});
  }
  return mesh;
}

}  // namespace fracas::mesh
