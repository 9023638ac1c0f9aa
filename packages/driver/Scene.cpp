#include "driver/Scene.hpp"

#include "fracas/Backend.hpp"
#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"
#include "mesh/MeshBroadcast.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/Partition.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace fracas::driver {

namespace {

std::vector<std::string> keysOf(const ModuleRegistry& modules) {
  std::vector<std::string> keys;
  for (const auto& f : modules.factories()) keys.push_back(f->key());
  return keys;
}

std::vector<int> partition(const MeshData& mesh, const Teuchos::Comm<int>& comm) {
  std::vector<int> parts;
  if (comm.getRank() == 0) parts = partitionElements(mesh, comm.getSize());
  parts.resize(mesh.triangles.size());
  Teuchos::broadcast(comm, 0, static_cast<int>(parts.size()), parts.data());
  return parts;
}

}  // namespace

Scene::Scene(const std::string& path, const ModuleRegistry& modules, Teuchos::RCP<const Teuchos::Comm<int>> comm)
    : ranks_(comm->getSize()) {
  Teuchos::ParameterList scene = params::readSceneFile(path);
  params::validate(scene, sceneValidParameters(keysOf(modules)), "Scene");
  settings_ = parseSceneSettings(scene);
  material_ = parseMaterial(scene.sublist("Material"));
  initialStress_ = parseInitialStress(scene.sublist("Initial Stress"), material_);

  const std::string sceneDirectory = std::filesystem::path(path).parent_path().string();
  MeshData meshData = buildMeshOnRoot(scene.sublist("Mesh"), sceneDirectory, *comm);
  for (const auto& factory : modules.factories())
    if (scene.isSublist(factory->key())) factory->prepareMesh(scene.sublist(factory->key()), meshData);
  quality_ = checkMesh(meshData);
  mesh_ = std::make_unique<Discretization>(meshData, partition(meshData, *comm), comm);

  std::vector<std::unique_ptr<Module>> physics;
  const FactoryContext context{meshData, material_, initialStress_, &physics};
  for (const auto& factory : modules.factories()) {
    if (!factory->alwaysPresent() && !scene.isSublist(factory->key())) continue;
    for (auto& m : factory->create(scene.sublist(factory->key()), context)) {
      moduleNames_.push_back(m->name());
      physics.push_back(std::move(m));
    }
  }
  integrator_ = std::make_unique<ExplicitIntegrator>(*mesh_, std::move(physics), registry_, material_, initialStress_);

  stable_ = integrator_->stableTimeStep();
  const auto& time = settings_.time;
  double dt = time.timeStep;
  if (dt == 0.0) {
    // The automatic step lands exactly on the end time.
    dt = time.endTime / std::ceil(time.endTime / (time.safetyFactor * stable_.dt));
  } else if (dt > stable_.dt && !time.forceTimeStep) {
    std::ostringstream msg;
    msg << "'Time step' in Scene->Time = " << dt << " s exceeds the stable limit " << stable_.dt << " s ("
        << stable_.reason << "); use a smaller step, 0 for automatic, or set 'Force time step' to true";
    throw InputError(msg.str());
  }
  numSteps_ = static_cast<long>(std::ceil(time.endTime / dt - 1e-9));
  integrator_->setTimeStep(dt);

  for (const auto& name : settings_.output.fields) {
    const FieldEntry* f = registry_.find(name);
    if (!f || !f->output) {
      std::string available;
      for (const auto& n : registry_.outputNames()) available += (available.empty() ? "" : ", ") + n;
      throw InputError("'" + name + "' in 'Fields' of Scene->Output is not an output field; available: " +
                       available);
    }
  }
}

void Scene::printDerived(std::ostream& out) const {
  const double dt = integrator_->timeStep();
  out << std::setprecision(6);
  out << "scene            " << settings_.name << "\n"
      << "ranks            " << ranks_ << "\n"
      << "kokkos backend   " << describe(backend()) << " per rank\n"
      << "nodes            " << mesh_->numGlobalNodes() << "\n"
      << "elements         " << mesh_->numGlobalElements() << "\n"
      << "edge length      " << quality_.minEdge << " .. " << quality_.maxEdge << " m\n"
      << "min altitude     " << quality_.minAltitude << " m\n"
      << "min quality      " << quality_.minQuality << " (1 = equilateral)\n"
      << "c_p, c_s         " << material_.pWaveSpeed() << ", " << material_.sWaveSpeed() << " m/s\n"
      << "stable dt        " << stable_.dt << " s (" << stable_.reason << ")\n"
      << "time step        " << dt << " s (" << dt / stable_.dt << " of stable)\n"
      << "end time         " << settings_.time.endTime << " s\n"
      << "steps            " << numSteps_ << "\n"
      << "modules          ";
  for (size_t i = 0; i < moduleNames_.size(); ++i) out << (i ? ", " : "") << moduleNames_[i];
  out << "\noutput           " << settings_.output.directory << "\n";
  for (const auto& m : integrator_->modules())
    for (const auto& [name, value] : m->derivedQuantities())
      out << std::left << std::setw(17) << name << value << "\n";
}

}  // namespace fracas::driver
