#pragma once
// MeshData as one byte buffer, to send it between ranks in a single broadcast.
#include "fracas/MeshData.hpp"

#include <vector>

namespace fracas::mesh {

std::vector<char> serializeMesh(const MeshData& mesh);
// Throws RunError if the bytes are not a serialized mesh (truncated, or from another version).
MeshData deserializeMesh(const std::vector<char>& bytes);

}  // namespace fracas::mesh
