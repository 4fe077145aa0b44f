#pragma once
// The pairwise terms of the method, each written once as a small pure function.
// Conventions: a is the particle being updated, b a neighbour,
//   r_ab = r_a - r_b, gradW = r_ab * F (F = kernel gradFactor, F <= 0).
#include "nami/physics/SchemeSettings.hpp"

namespace nami {

// Pressure term P_ab of  dv_a/dt = -sum_b m_b P_ab grad_a W_ab, from per-particle
// p, 1/rho and p/rho^2 (precomputed: no division per pair).
template <MomentumForm M>
inline double pressureTerm(double pa, double invRhoA, double pOverRho2A, double pb, double invRhoB,
                           double pOverRho2B) {
    if constexpr (M == MomentumForm::EnergyConserving)
        return (pa + pb) * invRhoA * invRhoB;
    else
        return pOverRho2A + pOverRho2B;
}

// Monaghan's artificial viscosity Pi_ab (zero for separating pairs).
inline double artificialViscosity(double vDotR, double r2, double h, double cMean, double rhoMean,
                                  double alpha, double beta) {
    if (vDotR >= 0) return 0;
    const double mu = h * vDotR / (r2 + 0.01 * h * h);
    return (-alpha * cMean * mu + beta * mu * mu) / rhoMean;
}

} // namespace nami
