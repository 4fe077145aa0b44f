#pragma once
// The pairwise terms of the method, each written once as a small pure function.
// Conventions: a is the particle being updated, b a neighbour,
//   r_ab = r_a - r_b, gradW = r_ab * F (F = kernel gradFactor, F <= 0).
#include "nami/core/Lanes.hpp"
#include "nami/physics/SchemeSettings.hpp"

#include <cmath>

namespace nami {

// Monaghan's artificial viscosity Pi_ab (zero for separating pairs).
// (h, alpha, beta in the lanes' precision)
template <class T>
inline T artificialViscosity(T vDotR, T r2, ScalarOf<T> h, T cMean, T rhoMean, ScalarOf<T> alpha,
                             ScalarOf<T> beta) {
    using S = ScalarOf<T>;
    const T mu = h * vDotR / (r2 + S(0.01 * h * h));
    return select(vDotR < 0, (-alpha * cMean * mu + beta * mu * mu) / rhoMean, splat<T>(0));
}

// Wall contact: a fluid particle closer than r0 to a wall particle is pushed straight
// away from it, with a spring and a dashpot:
//     a = (c0^2 / r0) (1 - r/r0)^2 - gamma(r) v_n,   gamma = 2 sqrt(2) (c0/r0) sqrt(1 - r/r0),
// r < r0 (0.7 dx), v_n the pair's relative velocity along r_ab (negative: approaching).
// The spring is stiff, smooth (zero at r0) and the step the sound speed sets holds it
// (stiffness 2 c0^2 (1 - r/r0) / r0^2, omega dt ~ 1 < 2); the dashpot damps it critically,
// so water thrown at a wall stops there instead of bouncing off (an elastic contact
// launched 5 m/s splashes off a dry slope). Needed because the kernel gradient vanishes
// as two particles meet (Wendland C2: its peak lies at r = h/2): a fluid particle squeezed
// into a wall particle's place, at a concave corner or as a thin sheet over a crest, feels
// no pressure force from it and slips through the layers. In a settled flow no fluid
// particle comes that close (the nearest lies ~dx from the wall's first layer).
// The pass sums it over a particle's wall neighbours and turns the sum onto the wall's
// outward normal, only while the particle is not moving away from the wall
// (Interactions.hpp: projectOnWallNormal): it never pulls, it does not hold water in the
// dips between wall particles, it never throws a particle off a corner, and it still
// pushes a particle come up beside a convex tip's last wall particle.
// Spring factor s (a = s (r_a - r_b)) and dashpot rate gamma [1/s]; 0 beyond r0.
inline double wallContactFactor(double r2, double r0, double strength) {
    if (r2 >= r0 * r0 || r2 <= 0) return 0;
    const double r = std::sqrt(r2), gap = 1 - r / r0;
    return strength * gap * gap / r;
}
inline double wallContactDamping(double r2, double r0, double rate) {
    if (r2 >= r0 * r0 || r2 <= 0) return 0;
    return rate * std::sqrt(1 - std::sqrt(r2) / r0);
}

} // namespace nami
