#include "fracas/mesh/MeshBroadcast.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/MeshSerialization.hpp"
#include "fracas/mesh/MeshSettings.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>

namespace fracas {

namespace {

// Teuchos counts in int: send large buffers in pieces.
constexpr long long chunkBytes = 1LL << 30;

void broadcastBytes(std::vector<char>& bytes, const Teuchos::Comm<int>& comm, int root) {
  long long size = static_cast<long long>(bytes.size());
  Teuchos::broadcast<int, long long>(comm, root, 1, &size);
  bytes.resize(size);
  for (long long start = 0; start < size; start += chunkBytes) {
    const int count = static_cast<int>(std::min(chunkBytes, size - start));
    Teuchos::broadcast<int, char>(comm, root, count, bytes.data() + start);
  }
}

std::vector<char> toBytes(const std::string& s) { return std::vector<char>(s.begin(), s.end()); }

enum Outcome : int { built = 0, inputError = 1, runError = 2 };

}  // namespace

void broadcastMesh(MeshData& mesh, const Teuchos::Comm<int>& comm, int root) {
  std::vector<char> bytes;
  if (comm.getRank() == root) bytes = mesh::serializeMesh(mesh);
  broadcastBytes(bytes, comm, root);
  if (comm.getRank() != root) mesh = mesh::deserializeMesh(bytes);
}

MeshData buildMeshOnRoot(Teuchos::ParameterList& meshList, const std::string& sceneDirectory,
                         const Teuchos::Comm<int>& comm, int root) {
  const bool isRoot = comm.getRank() == root;
  int outcome = built;
  std::vector<char> message;
  MeshData mesh;
  if (isRoot) {
    try {
      mesh = buildMesh(meshList, sceneDirectory);
    } catch (const InputError& e) {
      outcome = inputError;
      message = toBytes(e.what());
    } catch (const std::exception& e) {
      outcome = runError;
      message = toBytes(e.what());
    } catch (...) {
      outcome = runError;
      message = toBytes("building the mesh failed with an unknown exception");
    }
  }
  Teuchos::broadcast<int, int>(comm, root, 1, &outcome);
  broadcastBytes(message, comm, root);
  const std::string text(message.begin(), message.end());
  if (outcome == inputError) throw InputError(text);
  if (outcome == runError) throw RunError(text);

  broadcastMesh(mesh, comm, root);
  // The other ranks validate too, so their list holds the same defaults; it cannot fail unless the ranks
  // were given different scenes, which every rank must then hear about.
  int listFailed = 0;
  std::string why;
  if (!isRoot) {
    try {
      mesh::validateMeshList(meshList);
    } catch (const std::exception& e) {
      listFailed = 1;
      why = e.what();
    }
  }
  int anyFailed = 0;
  Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MAX, listFailed, Teuchos::outArg(anyFailed));
  if (anyFailed) {
    throw RunError("Scene->Mesh differs between ranks" + (why.empty() ? std::string() : ": " + why));
  }
  return mesh;
}

}  // namespace fracas
