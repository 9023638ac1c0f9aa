#pragma once
// A small partitioned mesh with registered fields whose values are known functions of the global id, so that
// whatever the output package writes can be checked against an independent expectation.
#include "fracas/Discretization.hpp"
#include "fracas/MeshData.hpp"
#include "fracas/StateRegistry.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <string>
#include <vector>

namespace fracas::test {

// nx x ny unit squares, each split into two counter-clockwise triangles; node id j * (nx + 1) + i.
MeshData gridMesh(int nx, int ny);
// Element e goes to rank e * size / numElements: consecutive blocks, all on rank 0 for one rank.
std::vector<int> blockPartition(size_t numElements, int size);

// The known values: `shift` tells one state from another.
double velocityValue(long long node, int component, double shift);
double stressValue(long long element, int component, double shift);
double energyValue(int component, double shift);
double damageValue(long long node, double shift);  // checkpoint-only, with -0.0 and a subnormal among them

// Registers velocity (Node, x y, output + checkpoint), stress (Element, xx yy xy, output + checkpoint), energy
// (Global, kinetic strain, output + checkpoint) and damage (Node, one component, checkpoint only).
class FieldFixture {
 public:
  FieldFixture(const MeshData& mesh, Teuchos::RCP<const Teuchos::Comm<int>> comm);
  FieldFixture(const FieldFixture&) = delete;
  FieldFixture& operator=(const FieldFixture&) = delete;

  void setState(double shift);  // fills the owned values with the known functions
  void spoil();                 // overwrites them with garbage

  Discretization disc;
  StateRegistry registry;
  std::vector<long long> nodeIds, elementIds;  // owned, in the owned maps' order
  std::vector<double> velocity, stress, energy, damage;
};

// A fresh directory under the system's temporary directory, the same on every rank; removed at the end.
class SharedTempDir {
 public:
  SharedTempDir(const Teuchos::Comm<int>& comm, const std::string& name);
  ~SharedTempDir();
  const std::string& path() const { return path_; }

 private:
  const Teuchos::Comm<int>& comm_;
  std::string path_;
};

Teuchos::RCP<const Teuchos::Comm<int>> worldComm();

}  // namespace fracas::test
