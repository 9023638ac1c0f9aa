#pragma once
// Where a station's values come from: a body station interpolates the nodes of the triangle that holds its
// point (linear shape functions; that element's stress), a fault station the two fault points around its
// projection on the fault.
#include "fracas/MeshData.hpp"
#include "fracas/faults/FaultNodes.hpp"

#include <array>
#include <optional>
#include <vector>

namespace fracas::stations {

struct ElementPoint {
  long long element = -1;            // global id: the lowest of the triangles that hold the point
  std::array<long long, 3> nodes{};  // its nodes
  std::array<double, 3> weights{};   // the point's barycentric coordinates (shape functions)
};

// Empty when no triangle holds the point.
std::optional<ElementPoint> locateInMesh(const MeshData& mesh, const std::array<double, 2>& point);

struct FaultPoint {
  size_t lower = 0, upper = 0;  // indices into the fault's points
  double weight = 0.0;          // of `upper`: value = (1 - weight) lower + weight upper
  double along = 0.0;           // [m] from the fault's first point
  double offset = 0.0;          // [m] from the point to the fault
};

// The projection of `point` on the polyline through the fault's points (in their order along the fault).
FaultPoint projectOnFault(const std::vector<faults::FaultNode>& points, const std::array<double, 2>& point);

}  // namespace fracas::stations
