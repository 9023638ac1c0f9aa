#pragma once
// A scene read from XML and built: validated parameters, mesh, partition, modules, integrator and time step.
// Building writes nothing, so a refused scene leaves earlier results untouched.
#include "fracas/driver/SceneSettings.hpp"
#include "fracas/Discretization.hpp"
#include "fracas/ExplicitIntegrator.hpp"
#include "fracas/ModuleRegistry.hpp"
#include "fracas/StateRegistry.hpp"
#include "fracas/mesh/MeshQuality.hpp"

#include <iosfwd>
#include <memory>

namespace fracas::driver {

class Scene {
 public:
  // Collective. Throws InputError for anything wrong in the scene, on every rank.
  Scene(const std::string& path, const ModuleRegistry& modules, Teuchos::RCP<const Teuchos::Comm<int>> comm);

  const SceneSettings& settings() const { return settings_; }
  const Material& material() const { return material_; }
  SceneSettings& settings() { return settings_; }
  const Discretization& mesh() const { return *mesh_; }
  ExplicitIntegrator& integrator() { return *integrator_; }
  const ExplicitIntegrator& integrator() const { return *integrator_; }
  StateRegistry& registry() { return registry_; }
  long numSteps() const { return numSteps_; }
  // The stable step found at set-up (computing it again is collective).
  const TimeStepLimit& stableLimit() const { return stable_; }

  // What a checkpoint records of the scene, so that a restart can refuse another one: every validated parameter
  // as "Scene->...->name = value" (Scene->Run and Scene->Checkpoint left out: they may change between the parts
  // of a run) and a digest of the mesh (a mesh file may change under the same name).
  const std::vector<std::string>& record() const { return record_; }
  // Wall seconds of the set-up's phases on this rank (mesh, mesh preparation, partition, modules, stable step).
  const std::vector<std::pair<std::string, double>>& setupSeconds() const { return setupSeconds_; }

  // "time step 0.0009 s, 1.95 of the stable limit 0.00046 s", with the substeps and both limits in multi-rate
  // stepping: for the messages of a run that went wrong.
  std::string describeTimeStep() const;

  // The derived quantities printed by --check (rank 0 prints).
  void printDerived(std::ostream& out) const;
  // The memory line of --check: this rank's arrays, per node, element and interface.
  void printMemory(std::ostream& out) const;

 private:
  // The shortest interval between the run's records (0: none), which bounds multi-rate stepping's long step.
  double shortestRecordInterval() const;

  SceneSettings settings_;
  Material material_;
  InitialStress initialStress_;
  MeshQuality quality_{};
  StateRegistry registry_;
  std::unique_ptr<Discretization> mesh_;
  std::unique_ptr<ExplicitIntegrator> integrator_;
  long long fastNodes_ = 0;  // multi-rate stepping
  TimeStepLimit stable_, stableSlow_;  // the whole system's limit; multi-rate stepping's slow nodes'
  long numSteps_ = 0;
  std::vector<std::string> moduleNames_;
  std::vector<std::string> record_;
  std::vector<std::pair<std::string, double>> setupSeconds_;
  int ranks_ = 1;
};

}  // namespace fracas::driver
