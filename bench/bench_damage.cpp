// What the damage zone costs: the interface kernel alone (law at both ends of every edge, deterministic gather)
// against the element kernel on the same mesh, and a whole step of the same block with the zone everywhere,
// with a zone that is only a band, and without a zone; and the price of a contact search enabled on a scene where
// nothing touches (NoZoneWithContactSearch against NoZone: the four sides; BandZoneWithBrokenInterfaceSearch
// against BandZone: the zone's interfaces, none of which breaks). Items are element + interface updates per step.
// Rerun: build/bench/bench_damage [--benchmark_filter=...]; quote ratios between rows of one run.
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/driver/Scene.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include <Tpetra_Core.hpp>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace fracas;

namespace {

// A square block of cells x cells km, 1 km structured cells, prestressed, with a line along its middle and a
// zone: "" (none), "band" (1.5 km either side of the line) or "everywhere".
// `contact`: "" (no search), "sides" (the four sides against each other) or "broken" (the zone's broken interfaces).
std::unique_ptr<driver::Scene> block(int cells, const std::string& zone, const std::string& contact = "") {
  const auto dir = std::filesystem::temp_directory_path() / ("fracas-bench-damage-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.xml").string();
  const double side = 1000.0 * cells;
  std::ostringstream xml;
  xml << "<ParameterList name=\"Scene\"><ParameterList name=\"Mesh\">"
         "<Parameter name=\"x max\" type=\"double\" value=\"" << side << "\"/>"
         "<Parameter name=\"y max\" type=\"double\" value=\"" << side << "\"/>"
         "<Parameter name=\"Element size\" type=\"double\" value=\"1000\"/>"
         "<Parameter name=\"Fine element size\" type=\"double\" value=\"1000\"/>"
         "<ParameterList name=\"Lines\"><ParameterList name=\"middle\"><Parameter name=\"Points\" "
         "type=\"Array(double)\" value=\"{" << 0.1 * side << ", " << 0.5 * side << ", " << 0.9 * side << ", "
      << 0.5 * side << "}\"/></ParameterList></ParameterList></ParameterList>"
         "<ParameterList name=\"Initial Stress\"><Parameter name=\"Type\" type=\"string\" value=\"depth\"/>"
         "</ParameterList>"
         "<ParameterList name=\"Initial Pulse\"><Parameter name=\"Width\" type=\"double\" value=\"5000\"/>"
         "<Parameter name=\"Amplitude x\" type=\"double\" value=\"0.001\"/></ParameterList>";
  if (!zone.empty())
    xml << "<ParameterList name=\"Damage Zone\"><Parameter name=\"Shape\" type=\"string\" value=\"" << zone
        << "\"/><Parameter name=\"Half width\" type=\"double\" value=\"1500\"/></ParameterList>";
  if (contact == "sides")  // every side against every other: the search runs each step, though nothing touches
    xml << "<ParameterList name=\"Contact\"><Parameter name=\"Surfaces\" type=\"string\" "
           "value=\"left, right, bottom, top\"/></ParameterList>";
  if (contact == "broken")  // checked each step; nothing breaks, so nothing is searched
    xml << "<ParameterList name=\"Contact\"><Parameter name=\"Broken interfaces\" type=\"bool\" "
           "value=\"true\"/></ParameterList>";
  xml << "</ParameterList>";
  std::ofstream(path) << xml.str();
  static const auto modules = driver::builtinModules();
  auto scene = std::make_unique<driver::Scene>(path, modules, Tpetra::getDefaultComm());
  std::filesystem::remove_all(dir);
  return scene;
}

size_t interfaceCount(driver::Scene& scene) {
  for (const auto& m : scene.integrator().modules())
    if (auto* z = dynamic_cast<const interfaces::DamageZoneModule*>(m.get())) return z->interfaces().numGlobal();
  return 0;
}

void WholeStep(benchmark::State& state, const std::string& zone, const std::string& contact = "") {
  auto scene = block(static_cast<int>(state.range(0)), zone, contact);
  auto& integrator = scene->integrator();
  integrator.initialize();
  for (auto _ : state) integrator.step();
  const double elements = static_cast<double>(scene->mesh().numGlobalElements());
  const double interfaces = static_cast<double>(interfaceCount(*scene));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * (elements + interfaces)));
  state.counters["elements"] = elements;
  state.counters["interfaces"] = interfaces;
  state.counters["stable dt"] = integrator.timeStep();
}

void NoZone(benchmark::State& state) { WholeStep(state, ""); }
void NoZoneWithContactSearch(benchmark::State& state) { WholeStep(state, "", "sides"); }
void BandZone(benchmark::State& state) { WholeStep(state, "band"); }
void BandZoneWithBrokenInterfaceSearch(benchmark::State& state) { WholeStep(state, "band", "broken"); }
void ZoneEverywhere(benchmark::State& state) { WholeStep(state, "everywhere"); }

// The modules' forces alone (no integrator update, no import), zone everywhere: elements, then interfaces.
void Forces(benchmark::State& state, bool interfaces) {
  auto scene = block(static_cast<int>(state.range(0)), "everywhere");
  auto& integrator = scene->integrator();
  integrator.initialize();
  for (int k = 0; k < 10; ++k) integrator.step();
  const StepState step = integrator.currentState();
  Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace> force("force", scene->mesh().numOwnedNodes(), 2);
  Module* module = nullptr;
  for (const auto& m : integrator.modules()) {
    const bool isZone = dynamic_cast<const interfaces::DamageZoneModule*>(m.get()) != nullptr;
    if (interfaces ? isZone : m->name() == "elasticity") module = m.get();
  }
  for (auto _ : state) {
    module->addForces(step, force);
    Kokkos::fence();
  }
  const double items = interfaces ? static_cast<double>(interfaceCount(*scene))
                                  : static_cast<double>(scene->mesh().numGlobalElements());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * items));
  state.counters[interfaces ? "interfaces" : "elements"] = items;
}

void ElementForces(benchmark::State& state) { Forces(state, false); }
void InterfaceForces(benchmark::State& state) { Forces(state, true); }

}  // namespace

BENCHMARK(ElementForces)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(InterfaceForces)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(NoZone)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(NoZoneWithContactSearch)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BandZone)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BandZoneWithBrokenInterfaceSearch)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(ZoneEverywhere)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
