// Throughput of the elastic core: the element-force kernel alone (with its deterministic gather) and a whole
// explicit step (kernel, gather, ghost import, integrator update, boundary modules). Items are element updates.
// Rerun: build/bench/bench_elastic [--benchmark_filter=...]; ratios between rows of one run are what to quote.
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/driver/Scene.hpp"
#include "fracas/elasticity/ElasticityModule.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <Tpetra_Core.hpp>
#include <Tpetra_MultiVector.hpp>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace fracas;

namespace {

MeshData structuredSquare(int cells) {
  Teuchos::ParameterList list;
  list.set("Source", std::string("structured"));
  list.set("x max", 1000.0 * cells);
  list.set("y max", 1000.0 * cells);
  list.set("Element size", 1000.0);
  return buildMesh(list, ".");
}

void ElementForces(benchmark::State& state) {
  const MeshData data = structuredSquare(static_cast<int>(state.range(0)));
  auto comm = Tpetra::getDefaultComm();
  Discretization mesh(data, std::vector<int>(data.triangles.size(), 0), comm);
  Material material;
  InitialStress prestress{-1e6, -2e6, 0.5e6};
  StateRegistry registry;
  MultiVector u(mesh.overlapNodeMap(), 2), f(mesh.ownedNodeMap(), 2);
  u.randomize(-1e-3, 1e-3);
  elasticity::ElasticityModule module(elasticity::DampingParameters{});
  module.setup({mesh, registry, material, prestress, u.getLocalViewDevice(Tpetra::Access::ReadOnly)});
  StepState step;
  step.displacementOverlap = u.getLocalViewDevice(Tpetra::Access::ReadOnly);
  const auto force = f.getLocalViewDevice(Tpetra::Access::ReadWrite);
  for (auto _ : state) {
    module.addForces(step, force);
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * mesh.numLocalElements());
  state.counters["elements"] = mesh.numLocalElements();
}

void WholeStep(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const auto dir = std::filesystem::temp_directory_path() / ("fracas-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.xml").string();
  std::ofstream(path) << "<ParameterList name=\"Scene\"><ParameterList name=\"Mesh\">"
                         "<Parameter name=\"Source\" type=\"string\" value=\"structured\"/>"
                         "<Parameter name=\"x max\" type=\"double\" value=\"" << 1000.0 * cells << "\"/>"
                         "<Parameter name=\"y max\" type=\"double\" value=\"" << 1000.0 * cells << "\"/>"
                         "<Parameter name=\"Element size\" type=\"double\" value=\"1000\"/></ParameterList>"
                         "<ParameterList name=\"Initial Pulse\"><Parameter name=\"Width\" type=\"double\" "
                         "value=\"5000\"/><Parameter name=\"Amplitude x\" type=\"double\" value=\"0.01\"/>"
                         "</ParameterList><ParameterList name=\"Boundaries\">"
                         "<ParameterList name=\"left\"><Parameter name=\"Type\" type=\"string\" value=\"absorbing\"/>"
                         "</ParameterList></ParameterList></ParameterList>";
  const auto modules = driver::builtinModules();
  driver::Scene scene(path, modules, Tpetra::getDefaultComm());
  auto& integrator = scene.integrator();
  integrator.initialize();
  for (auto _ : state) integrator.step();
  state.SetItemsProcessed(state.iterations() * scene.mesh().numGlobalElements());
  state.counters["elements"] = static_cast<double>(scene.mesh().numGlobalElements());
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(ElementForces)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMicrosecond);
BENCHMARK(WholeStep)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMicrosecond);
