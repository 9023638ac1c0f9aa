// A host application: it adds its own physics module to the built-in ones and runs a scene that asks for it.
// The module is the worked example of docs/plugins.md. It adds no force; it checks the conventions a module
// relies on, and main() compares what it saw with what the run must have done:
//  - addForces is called once for the initial accelerations and once per step, each time for the end of the
//    step: state.time + state.dt, so the last call is for the end time;
//  - every mesh node is owned by exactly one rank (the module's owned-node count, summed over ranks);
//  - a Global field registered with the StateRegistry (the call count) holds one value, the same on every rank.
#include <fracas/Parameters.hpp>
#include <fracas/driver/BuiltinModules.hpp>
#include <fracas/driver/RunLoop.hpp>
#include <fracas/driver/Scene.hpp>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace {

class CountingModule : public fracas::Module {
 public:
  std::string name() const override { return "host counter"; }

  void setup(const fracas::SetupContext& context) override {
    // The first numOwnedNodes() rows of every nodal view are this rank's own nodes; the rest are ghosts.
    ownedNodes_ = context.mesh.numOwnedNodes();
    context.registry.add({"host counter calls", fracas::Location::Global, {"value"}, "1", false, true,
                          [this](std::vector<double>& v) { v = {static_cast<double>(calls_)}; },
                          [this](const std::vector<double>& v) { calls_ = static_cast<long>(v.at(0)); }});
  }

  void addForces(const fracas::StepState& state, fracas::NodalView) override {
    ++calls_;
    lastForceTime_ = state.time + state.dt;  // the integrator's clock moves on only after the forces
  }

  // Printed by --check on rank 0 alone: nothing collective here.
  std::vector<std::pair<std::string, std::string>> derivedQuantities() const override {
    return {{"host counter", "counts force evaluations"}};
  }

  long calls() const { return calls_; }
  double lastForceTime() const { return lastForceTime_; }
  long ownedNodes() const { return ownedNodes_; }

 private:
  long calls_ = 0;
  double lastForceTime_ = -1.0;
  long ownedNodes_ = 0;
};

const CountingModule* counter = nullptr;  // the module the factory made, for main()'s checks

class CountingFactory : public fracas::ModuleFactory {
 public:
  std::string key() const override { return "Host Counter"; }
  std::string description() const override { return "Counts force evaluations."; }
  Teuchos::ParameterList validParameters() const override { return Teuchos::ParameterList("Host Counter"); }
  std::vector<std::unique_ptr<fracas::Module>> create(Teuchos::ParameterList& list,
                                                      const fracas::FactoryContext&) const override {
    fracas::params::validate(list, validParameters(), "Scene->Host Counter");
    auto module = std::make_unique<CountingModule>();
    counter = module.get();
    std::vector<std::unique_ptr<fracas::Module>> modules;
    modules.push_back(std::move(module));
    return modules;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard scope(&argc, &argv);
  if (argc != 2) {
    std::cerr << "usage: consumer SCENE.xml\n";
    return 1;
  }
  try {
    auto modules = fracas::driver::builtinModules();
    modules.add(std::make_unique<CountingFactory>());
    const auto comm = Tpetra::getDefaultComm();
    fracas::driver::Scene scene(argv[1], modules, comm);
    if (!counter) throw std::runtime_error("the scene made no Host Counter module");
    fracas::driver::runScene(scene, {});

    const long expectedCalls = scene.numSteps() + 1;  // the initial accelerations, then one per step
    const double endTime = scene.integrator().time();
    long ownedSum = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, counter->ownedNodes(), Teuchos::outArg(ownedSum));
    const bool callsOk = counter->calls() == expectedCalls;
    const bool timeOk = endTime > 0.0 && std::abs(counter->lastForceTime() - endTime) <= 1e-12 * endTime;
    const bool nodesOk = ownedSum == scene.mesh().numGlobalNodes();
    const bool resultsOk = std::filesystem::exists(scene.settings().output.directory + "/summary.json");
    if (comm->getRank() == 0)
      std::cout << "host module: " << counter->calls() << " force evaluations (expected " << expectedCalls
                << "), the last for t = " << counter->lastForceTime() << " s (end time " << endTime << " s), "
                << ownedSum << " owned nodes over " << comm->getSize() << " ranks (mesh: "
                << scene.mesh().numGlobalNodes() << ")"
                << (callsOk && timeOk && nodesOk && resultsOk ? ": ok" : ": WRONG") << std::endl;
    return callsOk && timeOk && nodesOk && resultsOk ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << std::endl;
    return 2;
  }
}
