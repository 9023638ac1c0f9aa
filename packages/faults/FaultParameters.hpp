#pragma once
// A fault in the scene: one sublist of "Faults", named after the mesh line it lies on.
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <utility>
#include <vector>

namespace fracas::faults {

struct NucleationPatch {
  bool enabled = false;
  double centerX = 0.0, centerY = 0.0;  // [m], projected on the fault
  double length = 0.0;                  // [m]
  double peakFriction = 0.0;            // f_s inside; 0: f_d + 0.9 (tau0 / sigma_n - f_d) at each node
  bool tapered = true;                  // cosine ramp of width taperWidth centred on each patch edge
  double taperWidth = 0.0;              // [m]
};

struct FaultSpec {
  std::string name;  // also the mesh line
  std::string method;
  double staticFriction, dynamicFriction, criticalSlip;
  double outputInterval;     // [s] between fault time-series records; 0: every output interval of the scene
  double ruptureThreshold;   // [m/s] slip rate that marks the rupture time
  NucleationPatch nucleation;
  // Derived at set-up (FaultFactory), for summary.json: R0, L_c, L_trans [m], S, wave speeds [m/s], ds [m].
  std::vector<std::pair<std::string, double>> scales;
};

Teuchos::ParameterList faultValidParameters();
Teuchos::ParameterList nucleationValidParameters();
// Validates "Scene->Faults->NAME" and reads it; bad friction is an InputError naming the parameters.
FaultSpec parseFault(const std::string& name, Teuchos::ParameterList& list);

}  // namespace fracas::faults
