#pragma once
// Putting an unordered set of mesh edges in path order, each edge oriented along the path: what users of a
// line or boundary (faults, traction conditions) expect, whatever order gmsh or a file lists them in.
#include "fracas/MeshData.hpp"

#include <optional>
#include <vector>

namespace fracas::mesh {

// The edges as one simple path starting at node `start`; nullopt if they do not form one.
std::optional<std::vector<Edge>> pathFrom(const std::vector<Edge>& edges, long long start);

// The edges as one simple path or closed loop, in the direction of edges[0]; nullopt if they form neither
// (branches, several pieces, repeated edges).
std::optional<std::vector<Edge>> pathAlongFirstEdge(const std::vector<Edge>& edges);

}  // namespace fracas::mesh
