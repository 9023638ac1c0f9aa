// A host application: it adds its own physics module to the built-in ones and runs a scene that asks for it.
// It checks that the module was composed in (called once per force evaluation) and that the run finished.
#include <fracas/driver/BuiltinModules.hpp>
#include <fracas/driver/RunLoop.hpp>
#include <fracas/driver/Scene.hpp>
#include <fracas/Parameters.hpp>

#include <Tpetra_Core.hpp>

#include <filesystem>
#include <iostream>

namespace {

long forceCalls = 0;

class CountingModule : public fracas::Module {
 public:
  std::string name() const override { return "host counter"; }
  void addForces(const fracas::StepState&, fracas::NodalView) override { ++forceCalls; }
};

class CountingFactory : public fracas::ModuleFactory {
 public:
  std::string key() const override { return "Host Counter"; }
  std::string description() const override { return "Counts force evaluations."; }
  Teuchos::ParameterList validParameters() const override { return Teuchos::ParameterList("Host Counter"); }
  std::vector<std::unique_ptr<fracas::Module>> create(Teuchos::ParameterList& list,
                                                      const fracas::FactoryContext&) const override {
    fracas::params::validate(list, validParameters(), "Scene->Host Counter");
    std::vector<std::unique_ptr<fracas::Module>> modules;
    modules.push_back(std::make_unique<CountingModule>());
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
    fracas::driver::Scene scene(argv[1], modules, Tpetra::getDefaultComm());
    fracas::driver::runScene(scene, {});
    const long expected = scene.numSteps() + 1;  // the initial accelerations, then one per step
    const bool ok = forceCalls == expected &&
                    std::filesystem::exists(scene.settings().output.directory + "/summary.json");
    std::cout << "host module called " << forceCalls << " times, expected " << expected
              << (ok ? ": ok" : ": WRONG") << std::endl;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << std::endl;
    return 2;
  }
}
