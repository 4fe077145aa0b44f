#pragma once
// PressureNoise: how far the pressure field is from smooth, the measure of "checkerboard"
// noise (neighbouring particles with alternating high and low pressure, the classic WCSPH
// defect that density diffusion removes). For each interior fluid particle a, its pressure
// is compared with the plane fitted through the pressures of its nearest neighbours (those
// within 1.5 dx: the 8 around it on a lattice; itself left out, wall particles included:
// their pressure continues the fluid's), by least squares weighted with W_ab V_b,
// V_b = m_b / rho_b, and evaluated at r_a. The fit is exact for any linear field, whatever
// the shape of the stencil (the hydrostatic field reads nothing, next to walls too); a
// smooth field differs from it by O(dx^2 grad^2 p), so little that resolution-scale
// curvature (a coarse impact) is not mistaken for noise; a checkerboard of amplitude A
// reads about A (the fitted plane averages it out). "Interior" means a full kernel support
// (sum_b V_b W_ab >= 0.95 over the kernel radius, the particle itself included):
// free-surface and splash particles, whose fit would be one-sided, are left out; so are
// particles whose stencil lies nearly on a line (the plane's value there weights the
// neighbours' pressures by absolute amounts summing to more than 2: an extrapolation that
// amplifies their differences, not a measure of them).
// The scale a test compares with is rho0 g dx, the pressure step between two rows of
// particles at rest: noise above it makes neighbours' pressures disagree by more than
// gravity's own gradient between them.
#include "nami/kernels/Kernels.hpp"
#include "nami/particles/Particles.hpp"

#include <cstddef>

namespace nami {

struct PressureNoise {
    double rms = 0, max = 0;     // of |p_a - p~_a| [Pa] over the interior fluid particles
    std::size_t interior = 0;    // how many were measured
};

// dx: the particle spacing (the stencil is 1.5 dx).
PressureNoise measurePressureNoise(const Particles& pa, const Kernel& kernel, double dx);

} // namespace nami
