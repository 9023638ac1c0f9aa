// Only rank 0 builds; every rank ends with rank 0's mesh, or with rank 0's error.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBroadcast.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <Teuchos_DefaultComm.hpp>
#include <gtest/gtest.h>
#include <mpi.h>

namespace fracas::test {
namespace {

// Rank 0's copy of a vector of fixed-size records, sent with plain MPI (not the package's serialization).
template <class T>
std::vector<T> rootCopy(const std::vector<T>& mine) {
  long long n = static_cast<long long>(mine.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<T> root(mine);
  root.resize(n);
  MPI_Bcast(root.data(), static_cast<int>(n * sizeof(T)), MPI_BYTE, 0, MPI_COMM_WORLD);
  return root;
}

std::string rootCopy(const std::string& mine) {
  const std::vector<char> chars = rootCopy(std::vector<char>(mine.begin(), mine.end()));
  return std::string(chars.begin(), chars.end());
}

void expectSameEdgeSets(const std::map<std::string, std::vector<Edge>>& mine) {
  const long long count = rootCopy(std::vector<long long>{static_cast<long long>(mine.size())}).at(0);
  ASSERT_EQ(static_cast<long long>(mine.size()), count);
  auto it = mine.begin();
  for (long long i = 0; i < count; ++i, ++it) {
    EXPECT_EQ(rootCopy(it->first), it->first);
    EXPECT_EQ(rootCopy(it->second), it->second) << it->first;
  }
}

void expectSameAsRoot(const MeshData& mesh) {
  EXPECT_EQ(rootCopy(mesh.nodes), mesh.nodes);
  EXPECT_EQ(rootCopy(mesh.triangles), mesh.triangles);
  expectSameEdgeSets(mesh.boundaries);
  expectSameEdgeSets(mesh.lines);
}

TEST(MeshBroadcast, EveryRankGetsRankZerosMesh) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("Fine element size", 0.2);
  addLine(list, "fault", {{2.0, 3.0}, {5.0, 5.0}, {8.0, 4.0}});
  const MeshData mesh = buildMeshOnRoot(list, "", *comm);
  EXPECT_GT(mesh.triangles.size(), 100u);
  EXPECT_EQ(mesh.lines.count("fault"), 1u);
  EXPECT_EQ(mesh.boundaries.size(), 4u);
  expectSameAsRoot(mesh);
  // Defaults are filled in on every rank, not only where the mesh was built.
  EXPECT_TRUE(list.isParameter("Growth distance"));
}

TEST(MeshBroadcast, BroadcastReplacesWhatOtherRanksHeld) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  MeshData mesh;
  if (comm->getRank() == 0) {
    auto list = rectangleList("structured", 2.0, 1.0, 0.25);
    mesh = buildMesh(list, "");
  } else {
    mesh.nodes = {{7, 7}};  // stale content that must disappear
    mesh.lines["stale"] = {{0, 0}};
  }
  broadcastMesh(mesh, *comm);
  EXPECT_EQ(mesh.triangles.size(), 2u * 8 * 4);
  EXPECT_EQ(mesh.lines.count("stale"), 0u);
  expectSameAsRoot(mesh);
}

TEST(MeshBroadcast, RootsInputErrorIsThrownOnEveryRank) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  addLine(list, "escaping", {{5.0, 5.0}, {15.0, 5.0}});
  const std::string message = inputErrorMessage([&] { buildMeshOnRoot(list, "", *comm); });
  EXPECT_NE(message.find("escaping"), std::string::npos) << message;
  EXPECT_EQ(rootCopy(message), message);
}

}  // namespace
}  // namespace fracas::test
