#pragma once
// The plane geometry behind a generated mesh: the rectangle's sides and the embedded polylines cut into
// pieces wherever they touch (a line ending on a side, two lines crossing or meeting), so that gmsh gets
// curves that meet only at shared points. Overlapping lines are rejected: an edge cannot belong to two faults.
#include "fracas/mesh/MeshSettings.hpp"

#include <array>
#include <vector>

namespace fracas::mesh {

enum Side { bottom = 0, right = 1, top = 2, left = 3 };
inline const char* sideName(int side) {
  static const char* names[] = {"bottom", "right", "top", "left"};
  return names[side];
}

struct Arrangement {
  std::vector<Point> points;  // distinct vertices; the four corners first (bottom-left, counter-clockwise)
  // Each polyline as a path of point indices from its first point to its last; consecutive entries are a piece.
  std::vector<std::vector<int>> linePaths;
  // Each side as a path of point indices in increasing x (bottom, top) or y (left, right).
  std::array<std::vector<int>, 4> sidePaths;
};

// Throws InputError for lines that overlap each other or run along a side.
Arrangement arrangeLines(const Rectangle& domain, const std::vector<Polyline>& lines);

}  // namespace fracas::mesh
