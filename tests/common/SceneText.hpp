#pragma once
// Helpers for tests that build scenes from XML text.
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/driver/Scene.hpp"
#include "fracas/Errors.hpp"

#include <Tpetra_Core.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fracas::test {

// A private temporary directory, the same path on every rank (rank 0's pid names it).
inline std::string tempDirectory(const std::string& tag) {
  auto comm = Tpetra::getDefaultComm();
  int pid = static_cast<int>(getpid());
  Teuchos::broadcast(*comm, 0, 1, &pid);
  const auto dir = std::filesystem::temp_directory_path() / ("fracas-" + tag + "-" + std::to_string(pid));
  if (comm->getRank() == 0) std::filesystem::create_directories(dir);
  comm->barrier();
  return dir.string();
}

// Writes `xml` (the content of <ParameterList name="Scene">) to a file and builds the scene.
inline std::unique_ptr<driver::Scene> sceneFromText(const std::string& body, const std::string& tag) {
  auto comm = Tpetra::getDefaultComm();
  const std::string path = tempDirectory(tag) + "/scene.xml";
  if (comm->getRank() == 0) std::ofstream(path) << "<ParameterList name=\"Scene\">\n" << body << "</ParameterList>\n";
  comm->barrier();
  static const auto modules = driver::builtinModules();
  return std::make_unique<driver::Scene>(path, modules, comm);
}

// Root-gathered values of a registered field (empty on other ranks).
inline std::vector<double> rootField(driver::Scene& scene, const std::string& name) {
  const FieldEntry* f = scene.registry().find(name);
  std::vector<double> owned;
  f->read(owned);
  return scene.mesh().gatherToRoot(f->location, f->numComponents(), owned);
}

// The largest nodal speed over `steps` steps from a fresh start (sampled every `every` steps and at the end).
inline double peakSpeedOver(driver::Scene& scene, int steps, int every = 20) {
  auto& integrator = scene.integrator();
  integrator.initialize();
  double peak = 0.0;
  for (int s = 1; s <= steps; ++s) {
    integrator.step();
    if (s % every == 0 || s == steps) peak = std::max(peak, integrator.maxSpeed());
  }
  return peak;
}

inline std::string rectangle(double xmin, double xmax, double ymin, double ymax, double size,
                             const std::string& source = "structured") {
  auto d = [](const char* name, double v) {
    return std::string("<Parameter name=\"") + name + "\" type=\"double\" value=\"" + std::to_string(v) + "\"/>\n";
  };
  return "<ParameterList name=\"Mesh\">\n<Parameter name=\"Source\" type=\"string\" value=\"" + source + "\"/>\n" +
         d("x min", xmin) + d("x max", xmax) + d("y min", ymin) + d("y max", ymax) + d("Element size", size) +
         "</ParameterList>\n";
}

// XML pieces of a scene.
inline std::string param(const std::string& name, double value) {
  std::ostringstream out;
  out.precision(12);
  out << "<Parameter name=\"" << name << "\" type=\"double\" value=\"" << value << "\"/>\n";
  return out.str();
}
inline std::string text(const std::string& name, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"string\" value=\"" + value + "\"/>\n";
}
inline std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">\n" + body + "</ParameterList>\n";
}

}  // namespace fracas::test
