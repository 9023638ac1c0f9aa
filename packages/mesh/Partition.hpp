#pragma once
// Splits the elements into parts (one per rank) with METIS on the dual graph (elements sharing an edge or joined
// by a cohesive interface are neighbours), with a fixed seed: the same mesh and part count always give the same partition. Elements are
// weighted by their work (the interfaces of a damage zone they compute).
#include "fracas/MeshData.hpp"

#include <vector>

namespace fracas {

// The part, 0 .. parts-1, of every element. parts == 1 gives all zeros without METIS. Throws InputError if
// there are fewer elements than parts, RunError if the mesh is too large for METIS's 32-bit indices or METIS
// fails.
std::vector<int> partitionElements(const MeshData& mesh, int parts);

}  // namespace fracas
