// fracas: runs a scene. Exit codes: 0 success, 1 usage, 2 bad input (nothing written), 3 the run failed
// (earlier results untouched, the failed run kept as <output>.failed), 130 interrupted (checkpoint written).
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/driver/ParameterDocs.hpp"
#include "fracas/driver/RunLoop.hpp"
#include "fracas/driver/Scene.hpp"
#include "fracas/driver/StopRequest.hpp"
#include "fracas/Errors.hpp"
#include "fracas/MpiStart.hpp"
#include "fracas/Version.hpp"
#include "fracas/output/Hdf5Status.hpp"

#include <Tpetra_Core.hpp>
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace {

const char* usage =
    "usage: fracas [options] SCENE.xml\n"
    "  Runs the scene (Teuchos XML; see docs/input.md). Results go to the scene's Output Directory.\n"
    "options:\n"
    "  --check             validate the scene and print the derived quantities (mesh, time step, steps); run nothing\n"
    "  --restart           continue an interrupted run from its latest checkpoint\n"
    "  --quiet             no progress lines\n"
    "  --stop-after N      write a checkpoint and stop after N steps, as if interrupted (resume with --restart)\n"
    "  --print-parameters  print the reference of every scene parameter (markdown) and exit\n"
    "  --version           print the version and exit\n"
    "  --help              this text\n"
    "Kokkos options (--kokkos-threads=N ...) are passed to Kokkos.\n";

int fail(const Teuchos::Comm<int>& comm, const std::string& what, int code) {
  std::cerr << "fracas: error: " << what << std::endl;
  // Ranks that failed alone must not leave the others waiting in a collective call.
  if (comm.getSize() > 1) MPI_Abort(MPI_COMM_WORLD, code);
  // HDF5 objects left open by a failed write (a full disk) make HDF5's clean-up in MPI_Finalize crash: leave
  // without it, keeping the exit code. The output files are closed or set aside already.
  if (fracas::hdf5::openObjectCount() > 0) {
    std::cout.flush();
    std::_Exit(code);
  }
  return code;
}

// Every rank of an mpirun prints its own: only the first speaks, before MPI is up to say which that is.
bool firstRank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"})
    if (const char* rank = std::getenv(name)) return std::string(rank) == "0";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Help and version before Kokkos and MPI start: Kokkos would answer --help with its own pages first.
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      if (firstRank()) std::cout << usage;
      return 0;
    }
    if (arg == "--version") {
      if (firstRank()) std::cout << "fracas " << FRACAS_VERSION << std::endl;
      return 0;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  fracas::preferLeanMpiSingleton();
  Tpetra::ScopeGuard scope(&argc, &argv);
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  auto refuse = [&](const std::string& why) {
    if (root) std::cerr << "fracas: " << why << "\n" << usage;
    return 1;
  };

  std::string scenePath;
  bool check = false;
  fracas::driver::RunOptions options;
  options.startSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--print-parameters") {
      if (root) fracas::driver::writeParameterReference(std::cout, fracas::driver::builtinModules());
      return 0;
    } else if (arg == "--check") {
      check = true;
    } else if (arg == "--restart") {
      options.restart = true;
    } else if (arg == "--quiet") {
      options.quiet = true;
    } else if (arg == "--stop-after") {
      if (i + 1 >= argc) return refuse("--stop-after needs a number of steps >= 0 after it");
      char* end = nullptr;
      const char* count = argv[++i];
      options.stopAfterSteps = std::strtol(count, &end, 10);
      if (end == count || *end != '\0' || options.stopAfterSteps < 0)
        return refuse(std::string("--stop-after needs a number of steps >= 0, not '") + count + "'");
    } else if (arg.size() > 1 && arg[0] == '-') {
      return refuse("unknown option '" + arg + "'");
    } else if (!scenePath.empty()) {
      return refuse("two scene files given ('" + scenePath + "' and '" + arg + "'): fracas runs one scene");
    } else {
      scenePath = arg;
    }
  }
  if (scenePath.empty()) return refuse("no scene file given");
  if (!std::filesystem::is_regular_file(scenePath))
    return refuse("the scene file '" + scenePath + "' " +
                  (std::filesystem::exists(scenePath) ? "is not a file (a directory?)" : "does not exist"));

  // From here on SIGINT/SIGTERM ask for a clean stop (checkpoint, exit 130) at the next step check.
  fracas::driver::installStopHandlers();
  try {
    const auto modules = fracas::driver::builtinModules();
    fracas::driver::Scene scene(scenePath, modules, comm);
    if (check) {
      if (root) scene.printDerived(std::cout);
      return 0;
    }
    if (root && !options.quiet && !scene.settings().run.quiet) scene.printDerived(std::cout);
    const auto outcome = fracas::driver::runScene(scene, options);
    return outcome == fracas::driver::RunOutcome::Interrupted ? 130 : 0;
  } catch (const fracas::InputError& e) {
    return fail(*comm, e.what(), 2);
  } catch (const fracas::RunError& e) {
    return fail(*comm, e.what(), 3);
  } catch (const std::exception& e) {
    return fail(*comm, std::string("internal error: ") + e.what(), 4);
  }
}
