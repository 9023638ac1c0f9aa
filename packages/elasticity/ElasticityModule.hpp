#pragma once
// Plane-strain elasticity of the triangles: lumped mass, element forces (CstKernel), optional viscous damping,
// strain energy, the element stress for output, and the elastic stable time step.
//
// Damping (both off by default):
//   mass-proportional       f = -alpha M v                 ("Mass damping" alpha [1/s]), integrated implicitly;
//   stiffness-proportional  S += beta C : dE/dt            ("Stiffness damping" beta [s]), explicit, so it
//                           shortens the stable step to 2/w (sqrt(1 + xi^2) - xi), xi = beta w / 2; with
//                           "Stiffness damping half width" > 0 it acts only in the elements whose centroid lies
//                           within that distance of the mesh lines (the faults), and only they shorten the step.
#include "fracas/elasticity/CstForces.hpp"
#include "fracas/elasticity/DirectCorners.hpp"
#include "fracas/elasticity/ElementRates.hpp"
#include "fracas/Module.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <vector>

namespace fracas::elasticity {

struct DampingParameters {
  double massProportional = 0.0;       // alpha [1/s]
  double stiffnessProportional = 0.0;  // beta [s]
  // Per global element id: whether the stiffness damping acts there; empty: everywhere.
  std::vector<char> stiffnessDampedElements;
};

Teuchos::ParameterList elasticityValidParameters();

class ElasticityModule : public Module {
 public:
  explicit ElasticityModule(const DampingParameters& damping) : damping_(damping) {}
  std::string name() const override { return "elasticity"; }

  void setup(const SetupContext& context) override;
  void addLumpedMass(Kokkos::View<double*, MemSpace> mass) const override;
  MemoryUse memoryUse() const override {
    return {viewBytes(geometry_.gradN, geometry_.area, cornerForces_, viscousPower_, viscousDissipation_,
                      massDampingDissipation_, mass_, direct_.target, direct_.shared.offsets,
                      direct_.shared.slots, direct_.shared.rows, direct_.blockFirstNode, direct_.blockFirstTarget),
            geometry_.area.extent(0), "element"};
  }
  void addNodalDamping(Kokkos::View<double* [3], MemSpace> damping) const override;
  TimeStepLimit stableTimeStep() const override;
  bool needsOverlapVelocity() const override { return damping_.stiffnessProportional > 0.0; }
  void addForces(const StepState& state, NodalView forceOwned) override;
  bool queuesLoops() const override { return true; }
  void accumulate(const StepState& state) override;
  // Multi-rate stepping: each rate computes the elements that touch its nodes (ElementRates.hpp).
  StepRate stepRate() const override { return StepRate::Split; }
  void splitRates(const Kokkos::View<const char*, MemSpace>& fastOverlapNodes) override;
  TimeStepLimit stableTimeStepAt(StepRate rate) const override {
    return rate == StepRate::Slow ? slowLimit_ : limit_;
  }
  void addForcesAt(StepRate rate, const StepState& state, NodalView forceOwned) override;
  void accumulateAt(StepRate rate, const StepState& state) override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;

  // Cauchy stress (xx, yy, xy) of the owned elements for the displacement `u` (overlap), entity-major.
  std::vector<double> ownedCauchyStress(const ConstNodalView& u) const;
  // The same for one local element at the current displacement (for stations; host views, no copy on host
  // backends).
  std::array<double, 3> cauchyStress(int localElement) const;

 private:
  HostCstKernel kernel(const StepState& state) const;
  // The elastic stable step over the local elements flagged in `among`, or all of them. Collective.
  TimeStepLimit elasticLimit(const std::vector<char>* among) const;
  // dissipation(k) += dt power(owned(k)) for the positions k listed, or for all of them.
  void accumulateViscous(double dt, const Kokkos::View<int*, MemSpace>* positions) const;
  // The same per node, for the owned nodes listed or all of them.
  void accumulateMassDamping(const StepState& state, const Kokkos::View<int*, MemSpace>* nodes) const;

  DampingParameters damping_;
  const Discretization* mesh_ = nullptr;
  double density_ = 0.0;
  ElasticConstants constants_{};
  ElementGeometry<MemSpace> geometry_;
  Kokkos::View<double* [2], MemSpace> cornerForces_;
  Kokkos::View<double*, MemSpace> viscousPower_;        // per local element, stiffness damping only
  Kokkos::View<double*, MemSpace> elementDamping_;      // per local element beta, with a damping layer only
  Kokkos::View<double*, MemSpace> viscousDissipation_;  // per owned element, accumulated
  // With stiffness damping: the owned elements are the local ones, in order (one rank: owned element k is element
  // k), so the element kernel sums the dissipation itself.
  bool ownedAreLocal_ = false;
  Kokkos::View<double*, MemSpace> massDampingDissipation_;  // per owned node, accumulated
  Kokkos::View<double*, MemSpace> mass_;                // per owned node (for mass damping)
  ConstNodalView displacement_;                         // the integrator's overlap displacement
  std::vector<double> elementOmega2_;  // per local element, its highest frequency squared
  std::vector<char> elementDamped_;    // per local element, whether the stiffness damping acts there
  TimeStepLimit limit_;
  DirectCorners direct_;     // single-rate stepping: the corners that add into their node directly
  ElementRates rates_;       // multi-rate stepping only
  TimeStepLimit slowLimit_;  // multi-rate stepping: over the elements of the slow nodes
};

}  // namespace fracas::elasticity
