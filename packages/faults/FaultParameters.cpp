#include "fracas/faults/FaultParameters.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

namespace fracas::faults {

Teuchos::ParameterList faultValidParameters() {
  Teuchos::ParameterList valid("fault");
  params::addString(valid, "Method", "split nodes",
                    "split nodes: traction at split nodes (Andrews 1999; Day et al. 2005), no penalty, runs at the "
                    "elastic time step. penalty: the two sides are separate surfaces held by a normal penalty and "
                    "an elastic friction spring (the paper's FDEM), node-to-segment pairing that follows the slip; "
                    "the penalty shortens the stable time step about 20 to 30 times. Inside a Scene->Damage Zone "
                    "either method becomes the zone's interfaces on the fault line, without cohesion (fixed node "
                    "pairs, penalty contact and friction with the penalty factors below, which need Method "
                    "penalty to be changed).",
                    {"split nodes", "penalty"});
  params::addDouble(valid, "Static friction", 0.6, "-", "Peak friction coefficient f_s.", 0.0);
  params::addDouble(valid, "Dynamic friction", 0.2, "-", "Residual friction coefficient f_d (below f_s).", 0.0);
  params::addDouble(valid, "Dc", 0.45, "m", "Slip-weakening distance D_c (> 0).", 0.0);
  params::addDouble(valid, "Output interval", 0.0, "s",
                    "Simulated time between records of the fault time series, written at multiples of it (blended "
                    "linearly from the two steps around a time between steps); 0: every 5 steps.", 0.0);
  params::addDouble(valid, "Rupture threshold", 1e-3, "m/s", "Slip rate that marks the rupture time.", 0.0);
  params::addDouble(valid, "Penalty factor", 1000.0, "-",
                    "Method penalty only: normal penalty p^c = factor E (Young's modulus), stiffness p^c / h per "
                    "unit fault length, h the element size at the node.", 0.0);
  params::addDouble(valid, "Friction penalty factor", 1.0, "-",
                    "Method penalty only: friction penalty p^f = factor p^c (1: a fault without cohesion; the "
                    "paper's cohesive interfaces use tau_p / (2 C_II^p)).", 0.0);
  params::addSublist(valid, "Nucleation", "A patch of lowered peak friction that starts the rupture.");
  return valid;
}

Teuchos::ParameterList nucleationValidParameters() {
  Teuchos::ParameterList valid("Nucleation");
  params::addDouble(valid, "Center x", 0.0, "m", "Patch centre, x (projected on the fault).");
  params::addDouble(valid, "Center y", 0.0, "m", "Patch centre, y (projected on the fault).");
  params::addDouble(valid, "Length", 0.0, "m", "Patch length along the fault (> 0).", 0.0);
  params::addDouble(valid, "Peak friction", 0.0, "-",
                    "f_s inside the patch, below tau0 / sigma_n; 0 picks f_d + 0.9 (tau0 / sigma_n - f_d) at each node, a tenth "
                    "of the dynamic stress drop below tau0.", 0.0);
  params::addString(valid, "Shape", "tapered",
                    "abrupt: the paper's step at the patch edges; tapered: a cosine ramp of Taper width centred on "
                    "each edge. Each fault node is weakened by the share of its tributary length inside the patch "
                    "(abrupt) or by the ramp averaged over it (tapered), so the patch acts with exactly Length on "
                    "any mesh.",
                    {"abrupt", "tapered"});
  params::addDouble(valid, "Taper width", 0.0, "m", "Width of the ramp (tapered); 0: a tenth of Length.", 0.0);
  return valid;
}

FaultSpec parseFault(const std::string& name, Teuchos::ParameterList& list) {
  const std::string where = "Scene->Faults->" + name;
  // Penalty parameters would silently do nothing with another method (checked before the defaults fill in).
  const auto* method = list.getPtr<std::string>("Method");
  for (const char* p : {"Penalty factor", "Friction penalty factor"})
    if (list.isParameter(p) && !(method && *method == "penalty"))
      throw InputError("'" + std::string(p) + "' in " + where + " needs Method penalty");
  params::validate(list, faultValidParameters(), where);
  FaultSpec f;
  f.name = name;
  f.method = list.get<std::string>("Method");
  f.staticFriction = list.get<double>("Static friction");
  f.dynamicFriction = list.get<double>("Dynamic friction");
  f.criticalSlip = list.get<double>("Dc");
  f.outputInterval = list.get<double>("Output interval");
  f.ruptureThreshold = list.get<double>("Rupture threshold");
  if (!(f.dynamicFriction <= f.staticFriction))
    throw InputError("'Dynamic friction' (" + std::to_string(f.dynamicFriction) + ") exceeds 'Static friction' (" +
                     std::to_string(f.staticFriction) + ") in " + where);
  if (!(f.criticalSlip > 0.0)) throw InputError("'Dc' in " + where + " must be positive");
  if (list.isSublist("Nucleation")) {
    auto& n = list.sublist("Nucleation");
    params::validate(n, nucleationValidParameters(), where + "->Nucleation");
    f.nucleation.enabled = true;
    f.nucleation.centerX = n.get<double>("Center x");
    f.nucleation.centerY = n.get<double>("Center y");
    f.nucleation.length = n.get<double>("Length");
    f.nucleation.peakFriction = n.get<double>("Peak friction");
    f.nucleation.tapered = n.get<std::string>("Shape") == "tapered";
    f.nucleation.taperWidth = n.get<double>("Taper width");
    if (!(f.nucleation.length > 0.0)) throw InputError("'Length' in " + where + "->Nucleation must be positive");
    if (f.nucleation.taperWidth == 0.0) f.nucleation.taperWidth = 0.1 * f.nucleation.length;
  }
  return f;
}

}  // namespace fracas::faults
