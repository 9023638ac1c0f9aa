#pragma once
// The scene's own sublists (everything that is not a physics module): run length and time step, output,
// checkpoints, progress reporting. Validated here, documented in docs/input.md.
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace fracas::driver {

struct TimeSettings {
  double endTime;       // [s]
  double timeStep;      // [s], 0: automatic
  double safetyFactor;  // fraction of the stable step used when automatic
  bool forceTimeStep;   // accept a user step above the stable limit
  int substeps;         // multi-rate stepping's short steps per step; 1: off, 0: automatic
};

struct OutputSettings {
  std::string directory;
  double interval;        // [s] simulated, 0: first and last state only
  double energyInterval;  // [s] simulated
  std::vector<std::string> fields;
};

struct CheckpointSettings {
  double interval;  // [s] simulated, 0: only on signals
  int keep;
};

struct RunSettings {
  double progressInterval;  // [s] wall clock
  bool quiet;
  double balanceTolerance;  // a run whose relative energy balance error exceeds this has failed
};

struct SceneSettings {
  std::string name;
  TimeSettings time;
  OutputSettings output;
  CheckpointSettings checkpoint;
  RunSettings run;
};

// The top level of a scene: its parameters and the names of the sublists it may hold (core + modules).
Teuchos::ParameterList sceneValidParameters(const std::vector<std::string>& moduleKeys);
Teuchos::ParameterList timeValidParameters();
Teuchos::ParameterList outputValidParameters();
Teuchos::ParameterList checkpointValidParameters();
Teuchos::ParameterList runValidParameters();

// Validates the core sublists of `scene` (creating empty ones with defaults where absent).
SceneSettings parseSceneSettings(Teuchos::ParameterList& scene);

}  // namespace fracas::driver
