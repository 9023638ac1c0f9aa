#pragma once
// Length and time scales of a slip-weakening rupture (docs/physics.md), for --check and the scenes.
namespace fracas::faults {

struct RuptureScales {
  double processZone;       // R0, constant D_c [m]
  double nucleationLength;  // L_c [m]
  double transitionLength;  // L_trans, Andrews 1985 / Xia et al. 2004 [m]
  double sRatio;            // S = (tau_p - tau0) / (tau0 - tau_r)
};

// mu, nu: shear modulus and Poisson's ratio; fs, fd, dc: friction; sigmaN > 0 the compressive normal stress,
// tau0 the initial shear traction (magnitudes).
RuptureScales ruptureScales(double mu, double nu, double fs, double fd, double dc, double sigmaN, double tau0);

// Rayleigh wave speed over c_s for Poisson's ratio nu (root of the Rayleigh equation).
double rayleighRatio(double nu);

}  // namespace fracas::faults
