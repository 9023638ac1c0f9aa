#include "fracas/driver/Scene.hpp"

#include "fracas/driver/TimeStepChoice.hpp"

#include "fracas/Backend.hpp"
#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/mesh/MeshBroadcast.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/MeshOrder.hpp"
#include "fracas/mesh/Partition.hpp"
#include "fracas/output/Checksum.hpp"
#include "fracas/output/RunDirectory.hpp"
#include "fracas/output/RunOnRoot.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <chrono>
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

std::string meshDigest(const MeshData& mesh) {
  std::uint64_t hash = fnv1a64(mesh.nodes.data(), mesh.nodes.size() * sizeof(mesh.nodes[0]));
  hash = fnv1a64(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]), hash);
  return "mesh = " + std::to_string(mesh.nodes.size()) + " nodes, " + std::to_string(mesh.triangles.size()) +
         " triangles, " + checksumText(hash);
}

std::vector<std::string> sceneRecord(const Teuchos::ParameterList& scene, const MeshData& mesh) {
  std::vector<std::string> record;
  for (const auto& line : params::flatten(scene, "Scene"))
    if (line.rfind("Scene->Run->", 0) != 0 && line.rfind("Scene->Checkpoint->", 0) != 0) record.push_back(line);
  record.push_back(meshDigest(mesh));
  return record;
}

// The most steps a run may take: 2^53, where a double stops counting exactly (far beyond any affordable run).
constexpr double maxSteps = 9007199254740992.0;

}  // namespace

Scene::Scene(const std::string& path, const ModuleRegistry& modules, Teuchos::RCP<const Teuchos::Comm<int>> comm)
    : ranks_(comm->getSize()) {
  Teuchos::ParameterList scene = params::readSceneFile(path);
  params::validate(scene, sceneValidParameters(keysOf(modules)), "Scene");
  settings_ = parseSceneSettings(scene);
  runOnRoot(*comm, [&] { RunDirectory::checkLocation(settings_.output.directory); });
  material_ = parseMaterial(scene.sublist("Material"));
  initialStress_ = parseInitialStress(scene.sublist("Initial Stress"), material_);

  const std::string sceneDirectory = std::filesystem::path(path).parent_path().string();
  auto lap = std::chrono::steady_clock::now();
  auto phase = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    setupSeconds_.push_back({name, std::chrono::duration<double>(now - lap).count()});
    lap = now;
  };
  MeshData meshData = buildMeshOnRoot(scene.sublist("Mesh"), sceneDirectory, *comm);
  phase("mesh");
  for (const auto& factory : modules.factories())
    if (scene.isSublist(factory->key())) factory->prepareMesh(scene.sublist(factory->key()), meshData);
  renumberNodesByFirstUse(meshData);
  quality_ = checkMesh(meshData);
  phase("mesh preparation");
  mesh_ = std::make_unique<Discretization>(meshData, partition(meshData, *comm), comm);
  phase("partition");

  std::vector<std::unique_ptr<Module>> physics;
  const FactoryContext context{meshData, material_, initialStress_, &physics};
  for (const auto& factory : modules.factories()) {
    if (!factory->alwaysPresent() && !scene.isSublist(factory->key())) continue;
    for (auto& m : factory->create(scene.sublist(factory->key()), context)) {
      moduleNames_.push_back(m->name());
      physics.push_back(std::move(m));
    }
  }
  // After the factories validated (and filled in) their sublists.
  record_ = sceneRecord(scene, meshData);
  integrator_ = std::make_unique<ExplicitIntegrator>(*mesh_, std::move(physics), registry_, material_, initialStress_);
  phase("modules");

  stable_ = integrator_->stableTimeStep();
  phase("stable step");
  if (!(std::isfinite(stable_.dt) && stable_.dt > 0.0)) {
    std::ostringstream msg;
    msg << "the stable time step is " << stable_.dt << " s (" << stable_.reason
        << "): check the material (Density, Young's modulus) and the mesh";
    throw InputError(msg.str());
  }
  const auto& time = settings_.time;
  if (time.substeps != 1) {
    integrator_->splitRates();
    stableSlow_ = integrator_->slowStableTimeStep();
    fastNodes_ = integrator_->fastNodeCount();
  }
  const TimeStepChoice choice = chooseTimeStep(time, stable_, stableSlow_, shortestRecordInterval());
  const double dt = choice.dt;
  const double steps = std::ceil(time.endTime / dt - 1e-9);
  if (!(steps <= maxSteps)) {
    std::ostringstream msg;
    msg << "'End time' in Scene->Time = " << time.endTime << " s at a time step of " << dt << " s ("
        << stable_.reason << ") takes " << steps << " steps, more than the " << maxSteps
        << " a run may take: shorten End time or coarsen the mesh";
    throw InputError(msg.str());
  }
  numSteps_ = static_cast<long>(steps);
  integrator_->setTimeStep(dt);
  if (time.substeps != 1) integrator_->setSubsteps(choice.substeps);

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

double Scene::shortestRecordInterval() const {
  const auto& output = settings_.output;
  double shortest = 0.0;
  const auto consider = [&](double interval) {
    if (interval > 0.0 && (shortest == 0.0 || interval < shortest)) shortest = interval;
  };
  consider(output.interval);
  consider(output.energyInterval);
  for (const auto& m : integrator_->modules()) consider(m->recordInterval());
  return shortest;
}

std::string Scene::describeTimeStep() const {
  const double dt = integrator_->timeStep();
  std::ostringstream out;
  out << "time step " << dt << " s, ";
  if (integrator_->multiRate()) {
    const int m = integrator_->substeps();
    out << dt / stableSlow_.dt << " of the slow nodes' limit " << stableSlow_.dt << " s, in " << m << " substeps of "
        << dt / m << " s, " << dt / m / stable_.dt << " of the stable limit " << stable_.dt << " s";
  } else {
    out << dt / stable_.dt << " of the stable limit " << stable_.dt << " s";
  }
  return out.str();
}

void Scene::printMemory(std::ostream& out) const {
  const double nodes = mesh_->numOverlapNodes();
  const size_t nodal = mesh_->memoryBytes() + integrator_->nodalStateBytes();
  size_t total = nodal;
  std::ostringstream parts;
  parts << std::setprecision(3) << "mesh and nodal state " << nodal / 1e6 << " MB (" << nodal / nodes
        << " B per node, elements' nodes and gathers included)";
  for (const auto& m : integrator_->modules()) {
    const MemoryUse use = m->memoryUse();
    if (use.bytes == 0) continue;
    total += use.bytes;
    parts << "; " << m->name() << " " << use.bytes / 1e6 << " MB";
    if (use.entities > 0) parts << " (" << static_cast<double>(use.bytes) / use.entities << " B per " << use.entity << ")";
  }
  out << "memory           " << std::setprecision(3) << total / 1e6 << " MB on rank 0: " << parts.str()
      << std::setprecision(6) << "\n";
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
      << "min quality      " << quality_.minQuality << " (1 = equilateral) at element " << quality_.worstElement
      << " (" << quality_.worstCentroid[0] << ", " << quality_.worstCentroid[1] << ")\n"
      << "c_p, c_s         " << material_.pWaveSpeed() << ", " << material_.sWaveSpeed() << " m/s\n"
      << "stable dt        " << stable_.dt << " s (" << stable_.reason << ")\n"
      << "time step        " << dt << " s (" << dt / stable_.dt << " of stable)\n";
  if (integrator_->multiRate()) {
    const int m = integrator_->substeps();
    out << "multi-rate       " << m << " substeps of " << dt / m << " s (" << dt / m / stable_.dt
        << " of stable) for the " << fastNodes_ << " nodes of the elements at the springs; the step is "
        << dt / stableSlow_.dt << " of the other nodes' limit, " << stableSlow_.dt << " s (" << stableSlow_.reason
        << ")\n";
  }
  out << "end time         " << settings_.time.endTime << " s\n"
      << "steps            " << numSteps_ << "\n"
      << "modules          ";
  for (size_t i = 0; i < moduleNames_.size(); ++i) out << (i ? ", " : "") << moduleNames_[i];
  out << "\noutput           " << settings_.output.directory << "\n";
  printMemory(out);
  for (const auto& m : integrator_->modules())
    for (const auto& [name, value] : m->derivedQuantities())
      out << std::left << std::setw(17) << name << value << "\n";
  if (quality_.minQuality < poorQuality) {
    // The elastic step follows the smallest altitude: the sliver alone multiplies the steps by about this.
    const double cost = quality_.medianAltitude / quality_.minAltitude;
    out << "warning: element " << quality_.worstElement << " at (" << quality_.worstCentroid[0] << ", "
        << quality_.worstCentroid[1] << ") has quality " << quality_.minQuality << " (below " << poorQuality
        << "): its altitude " << quality_.minAltitude << " m is 1/" << cost << " of the median element's "
        << quality_.medianAltitude << " m, so it sets the time step and the run takes up to " << cost
        << " times the steps (" << numSteps_ << ") a mesh without slivers would; remesh or move its nodes\n";
  }
}

}  // namespace fracas::driver
