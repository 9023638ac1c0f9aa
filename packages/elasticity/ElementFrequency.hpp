#pragma once
// The highest natural frequency of one lumped-mass constant-strain triangle. The largest element frequency
// bounds the mesh's (Rayleigh quotient: x'Kx / x'Mx = sum x'K_e x / sum x'M_e x <= max_e of the element ratio),
// so 2 / omega_max is an honest stable step for central differences.
namespace fracas::elasticity {

// gradN[a][d]: shape-function gradients; area [m^2]; lambda, mu [Pa]; density [kg/m^3]. Returns omega^2 [1/s^2].
double maxElementOmegaSquared(const double (&gradN)[3][2], double area, double lambda, double mu, double density);

// The largest eigenvalue of a symmetric n x n matrix (row-major, destroyed), by cyclic Jacobi rotations.
double largestSymmetricEigenvalue(double* a, int n);

}  // namespace fracas::elasticity
