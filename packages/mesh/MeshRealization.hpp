#pragma once
// Mesh realizations: FDEM cracks follow element edges, so one mesh is one sample of the crack paths. A
// realization is the same mesh with every node that lies off the boundaries and off the lines moved by a random
// offset: statistically the same mesh (same sizes, same grading), other edges, and exactly the same fault and
// boundary geometry.
#include "fracas/MeshData.hpp"

#include <cstdint>

namespace fracas {

// Moves the free nodes of `mesh` by offsets of up to `amplitude` x the shortest edge at each node, in random
// directions drawn from `seed` (the same seed gives the same mesh on every machine). A move that would shrink an
// adjacent triangle below a third of its area is halved, up to three times, then dropped.
void perturbFreeNodes(MeshData& mesh, uint64_t seed, double amplitude);

}  // namespace fracas
