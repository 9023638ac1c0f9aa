#include "fracas/mesh/GmshSession.hpp"

#include "fracas/Errors.hpp"

#include <gmsh.h>

namespace fracas::mesh {

namespace {
bool sessionOpen = false;  // gmsh is one global instance per process
}

GmshSession::GmshSession(const std::string& modelName) {
  if (sessionOpen) throw RunError("internal error: a gmsh session is already open");
  // No configuration files: a user's gmshrc must not change our meshes.
  gmsh::initialize(0, nullptr, false);
  sessionOpen = true;
  try {
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.AbortOnError", 2);  // throw, do not exit
    gmsh::option::setNumber("General.Verbosity", 2);     // keep errors and warnings in the log
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::logger::start();
    gmsh::model::add(modelName);
  } catch (...) {
    gmsh::finalize();
    sessionOpen = false;
    throw RunError("cannot start gmsh");
  }
}

GmshSession::~GmshSession() {
  // A destructor must not throw, and gmsh reports by throwing.
  try {
    gmsh::logger::stop();
  } catch (...) {
  }
  try {
    gmsh::finalize();
  } catch (...) {
  }
  sessionOpen = false;
}

std::vector<std::string> GmshSession::newErrors() {
  std::vector<std::string> log;
  gmsh::logger::get(log);
  std::vector<std::string> errors;
  for (size_t i = logLinesSeen_; i < log.size(); ++i) {
    if (log[i].rfind("Error", 0) == 0) errors.push_back(log[i]);
  }
  logLinesSeen_ = log.size();
  return errors;
}

void GmshSession::run(const std::string& context, const std::function<void()>& calls) {
  try {
    calls();
  } catch (const std::exception&) {
    throw;  // ours (InputError, RunError) or the system's (bad_alloc): not gmsh's
  } catch (const std::string& gmshMessage) {
    newErrors();
    throw InputError(context + ": " + gmshMessage);
  } catch (...) {
    throw InputError(context + ": gmsh failed without a message");
  }
  const auto errors = newErrors();
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
    throw InputError(context + ": " + all);
  }
}

}  // namespace fracas::mesh
