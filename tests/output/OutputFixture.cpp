#include "OutputFixture.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>

#include <unistd.h>

#include <filesystem>
#include <limits>

namespace fracas::test {

MeshData gridMesh(int nx, int ny) {
  MeshData mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.nodes.push_back({double(i), double(j)});
  auto id = [nx](int i, int j) { return static_cast<long long>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

std::vector<int> blockPartition(size_t numElements, int size) {
  std::vector<int> part(numElements);
  for (size_t e = 0; e < numElements; ++e) part[e] = static_cast<int>(e * size / numElements);
  return part;
}

double velocityValue(long long node, int component, double shift) { return (node + 0.1 * component) / 3.0 + shift; }
double stressValue(long long element, int component, double shift) {
  return -(10.0 * element + component) * 1e6 / 7.0 + shift;
}
double energyValue(int component, double shift) { return component == 0 ? shift + 0.5 : 2 * shift + 1.0 / 3.0; }
double damageValue(long long node, double shift) {
  if (node == 0) return -0.0;
  if (node == 1) return std::numeric_limits<double>::denorm_min();
  return node * node / 11.0 + shift;
}

FieldFixture::FieldFixture(const MeshData& mesh, Teuchos::RCP<const Teuchos::Comm<int>> comm)
    : disc(mesh, blockPartition(mesh.triangles.size(), comm->getSize()), comm) {
  for (auto g : disc.ownedNodeMap()->getNodeElementList()) nodeIds.push_back(g);
  for (auto g : disc.ownedElementMap()->getNodeElementList()) elementIds.push_back(g);
  auto reader = [](const std::vector<double>& source) {
    return [&source](std::vector<double>& values) { values = source; };
  };
  auto writer = [](std::vector<double>& target) {
    return [&target](const std::vector<double>& values) { target = values; };
  };
  registry.add({"velocity", Location::Node, {"x", "y"}, "m/s", true, true, reader(velocity), writer(velocity)});
  registry.add({"stress", Location::Element, {"xx", "yy", "xy"}, "Pa", true, true, reader(stress), writer(stress)});
  registry.add({"energy", Location::Global, {"kinetic", "strain"}, "J/m", true, true, reader(energy), writer(energy)});
  registry.add({"damage", Location::Node, {"value"}, "-", false, true, reader(damage), writer(damage)});
  setState(0.0);
}

void FieldFixture::setState(double shift) {
  velocity.clear(), stress.clear(), energy.clear(), damage.clear();
  for (auto g : nodeIds) {
    for (int c = 0; c < 2; ++c) velocity.push_back(velocityValue(g, c, shift));
    damage.push_back(damageValue(g, shift));
  }
  for (auto g : elementIds)
    for (int c = 0; c < 3; ++c) stress.push_back(stressValue(g, c, shift));
  for (int c = 0; c < 2; ++c) energy.push_back(energyValue(c, shift));
}

void FieldFixture::spoil() {
  for (auto* values : {&velocity, &stress, &energy, &damage})
    for (auto& v : *values) v = 12345.678;
}

SharedTempDir::SharedTempDir(const Teuchos::Comm<int>& comm, const std::string& name) : comm_(comm) {
  if (comm.getRank() == 0) {
    path_ = (std::filesystem::temp_directory_path() /
             ("fracas-output-" + std::to_string(::getpid()) + "-" + name)).string();
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  int length = static_cast<int>(path_.size());
  Teuchos::broadcast(comm, 0, &length);
  path_.resize(length);
  Teuchos::broadcast(comm, 0, length, path_.data());
}

SharedTempDir::~SharedTempDir() {
  comm_.barrier();  // every rank is done with the files
  if (comm_.getRank() == 0) {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
}

Teuchos::RCP<const Teuchos::Comm<int>> worldComm() { return Teuchos::DefaultComm<int>::getComm(); }

}  // namespace fracas::test
