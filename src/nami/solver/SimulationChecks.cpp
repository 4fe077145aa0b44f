// Simulation's checks of its own state, run every step: whether any fluid particle has
// gone unsound (non-finite, out through a wall, density out of its plausible band), which
// are stray splash (findStraySplash, for removeStraySplash), and the particle to name when
// the time step collapses.
#include "nami/solver/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace nami {

Simulation::StateCheck Simulation::checkState() const {
    const double rho0 = settings_.eos.rho0;
    struct Health {
        bool finite, inside;
        double ratio;
        bool sound() const { return finite && inside && ratio > 0.7 && ratio < 1.3; }
    };
    auto health = [&](std::size_t i) {
        return Health{std::isfinite(pa_.x[i]) && std::isfinite(pa_.z[i]) &&
                          std::isfinite(pa_.vx[i]) && std::isfinite(pa_.vz[i]) &&
                          std::isfinite(pa_.rho[i]),
                      pa_.x[i] >= domainX0_ && pa_.x[i] <= domainX1_ && pa_.z[i] >= domainZ0_,
                      pa_.rho[i] / rho0};
    };
    // First whether any fluid particle may be unsound, by comparisons alone (no division;
    // this runs every step): a density band a little narrower than health()'s, so that
    // every particle it calls unsound is caught here too.
    const double lo = 0.7 * rho0 * (1 + 1e-9), hi = 1.3 * rho0 * (1 - 1e-9);
    const double x0 = domainX0_, x1 = domainX1_, z0 = domainZ0_;
    const int* __restrict type = pa_.type.data();
    const double* __restrict px = pa_.x.data(), * __restrict pz = pa_.z.data();
    const double* __restrict pvx = pa_.vx.data(), * __restrict pvz = pa_.vz.data();
    const double* __restrict prho = pa_.rho.data();
    const long suspects = reduceOverParticles(
        &stencil_, int(pa_.size()), 0L,
        [=](int i) {
            const double x = px[i], z = pz[i], rho = prho[i];
            const bool plausible = std::isfinite(z) && std::isfinite(pvx[i]) &&
                                   std::isfinite(pvz[i]) && x >= x0 && x <= x1 && z >= z0 &&
                                   rho > lo && rho < hi; // (false for any NaN)
            return long(type[i] == 0 && !plausible);
        },
        std::plus<long>());
    // Splash beyond the walls' outer line above their top (rare): each such particle is
    // remembered as gone over the walls (wentOverTheWalls). (A loop of its own: folded into
    // the one above, the test made that loop three times the instructions.)
    const double wallsX0 = wallsX0_, wallsX1 = wallsX1_, top = wallTop_;
    auto flyingOver = [=](int i) { // (no branch: the loop stays short)
        const double x = px[i];
        return (type[i] == 0) & ((x < wallsX0) | (x > wallsX1)) & (pz[i] > top);
    };
    const long overTheWalls = reduceOverParticles(
        &stencil_, int(pa_.size()), 0L, [=](int i) { return long(flyingOver(i)); },
        std::plus<long>());
    if (overTheWalls > 0)
        for (int i = 0; i < int(pa_.size()); ++i)
            if (flyingOver(i)) seenOverTheWalls_.insert(pa_.id[std::size_t(i)]);
    if (suspects == 0) return {};
    // The first unsound fluid particle in memory (the same one whatever the thread count).
    const long n = long(pa_.size());
    const long firstBad = reduceOverParticles(
        &stencil_, int(n), n,
        [&](int i) {
            return pa_.type[std::size_t(i)] == 0 && !health(std::size_t(i)).sound() ? long(i) : n;
        },
        [](long a, long b) { return std::min(a, b); });
    if (firstBad < n) {
        const std::size_t i = std::size_t(firstBad);
        const auto [finite, inside, ratio] = health(i);
        using Problem = StateCheck::Problem;
        std::ostringstream s;
        Problem problem;
        if (!finite) {
            problem = Problem::NonFinite;
            s << "non-finite position, velocity or density";
        } else if (!inside && wentOverTheWalls(i)) { // (a splash thrown higher than the walls)
            problem = Problem::OverTheWalls;
            s << "a fluid particle escaped the domain over the top of the walls (their highest "
              << "particle at z = " << wallTop_ << " m; the domain spans x " << domainX0_ << " to "
              << domainX1_ << " m, the walls with a margin of 2 kernel radii)";
        } else if (!inside) {
            problem = Problem::ThroughAWall;
            s << "a fluid particle escaped the domain through a wall (walls span x " << domainX0_
              << " to " << domainX1_ << " m, z from " << domainZ0_ << " m, with a margin of 2 "
              << "kernel radii)";
        } else {
            problem = Problem::DensityOutOfBand;
            s << "density out of the plausible band 0.7-1.3 rho0 (rho/rho0 = " << ratio << ")";
        }
        s << " at particle id " << pa_.id[i] << ", position (" << pa_.x[i] << ", " << pa_.z[i]
          << "), velocity (" << pa_.vx[i] << ", " << pa_.vz[i] << ")";
        return {problem, s.str()};
    }
    return {};
}

std::vector<char> Simulation::findStraySplash(std::vector<std::string>& lines) const {
    lines.clear();
    const double rho0 = settings_.eos.rho0;
    std::vector<char> marks(pa_.size(), notRemoved);
    // Splash over the walls: beyond the wall particles' outer line above their top (nothing
    // of the model is there to carry it), or out of the domain having gone over (its flight
    // traced back: wentOverTheWalls); one out through a wall is left for checkState.
    auto where = [&](std::size_t i) {
        std::ostringstream s;
        s << "id " << pa_.id[i] << " at (" << pa_.x[i] << ", " << pa_.z[i] << ") m, velocity ("
          << pa_.vx[i] << ", " << pa_.vz[i] << ") m/s, ";
        return s.str();
    };
    auto overTheWalls = [&](std::size_t i) {
        const double x = pa_.x[i];
        return ((x < wallsX0_ || x > wallsX1_) && pa_.z[i] > wallTop_) ||
               ((x < domainX0_ || x > domainX1_) && wentOverTheWalls(i));
    };
    // First whether there is any, in parallel: this runs every step.
    const long suspects = reduceOverParticles(
        &stencil_, int(pa_.size()), 0L,
        [&](int i) {
            const double ratio = pa_.rho[std::size_t(i)] / rho0;
            return long(pa_.isFluid(std::size_t(i)) &&
                        ((std::isfinite(ratio) && !(ratio > 0.7 && ratio < 1.3)) ||
                         overTheWalls(std::size_t(i))));
        },
        std::plus<long>());
    if (suspects == 0) return marks;
    for (std::size_t i = 0; i < pa_.size(); ++i) {
        const double ratio = pa_.rho[i] / rho0;
        if (pa_.isFluid(i) && overTheWalls(i)) {
            std::ostringstream s;
            s << where(i) << "thrown over the walls (their highest particle at z = " << wallTop_
              << " m)";
            lines.push_back(s.str());
            marks[i] = overWallsRemoval;
            continue;
        }
        if (!pa_.isFluid(i) || (ratio > 0.7 && ratio < 1.3) || !std::isfinite(ratio)) continue;
        if (!listValid_ || listReleased_) continue; // no stencil to judge by: checkState decides
        // The water around it, over its cell stencil (candidates beyond the kernel's
        // radius read W = 0).
        double support = 0;
        std::visit(
            [&](const auto& kernel) {
                support = pa_.m[i] / pa_.rho[i] * kernel.W(0);
                const CellStencil::Runs& runs = stencil_.runs(i);
                for (int r = 0; r < runs.count; ++r)
                    for (int b = runs.first[r]; b < runs.last[r]; ++b)
                        if (std::size_t(b) != i && pa_.isFluid(std::size_t(b)))
                            support +=
                                pa_.m[b] / pa_.rho[b] *
                                kernel.W(std::hypot(pa_.x[i] - pa_.x[b], pa_.z[i] - pa_.z[b]));
            },
            kernel_);
        if (support >= strayFluidSupport) continue;
        std::ostringstream s;
        s << where(i) << "rho/rho0 " << ratio << ", fluid kernel sum " << support;
        lines.push_back(s.str());
        marks[i] = strayRemoval;
    }
    return marks;
}

// Whether fluid particle i, out of the domain sideways, left it over the top of the walls:
// seen beyond the wall particles' outer line above their top at some step (checkState);
// else its flight traced back to that line, under gravity alone, says at what height it
// crossed it (a particle that crossed it within a step, or before a restart). The trace
// alone is not enough: beyond the walls a splash particle meets the rest of the splash and
// the walls' outer face (the dam break in a tank lower than its run-up, dx 0.05: one went
// over at z 2.1 m, the walls' top at 1.975, was thrown back against their outer face and out
// again at 6.5 m/s, and its flight traced back crossed the line at 1.63 m: "through a wall").
bool Simulation::wentOverTheWalls(std::size_t i) const {
    if (seenOverTheWalls_.count(pa_.id[i])) return true;
    const double x = pa_.x[i], z = pa_.z[i], u = pa_.vx[i], w = pa_.vz[i];
    const double beyond = x > wallsX1_ ? x - wallsX1_ : x < wallsX0_ ? wallsX0_ - x : 0;
    if (!(beyond > 0) || !(std::abs(u) > 0)) return z > wallTop_;
    const double tau = beyond / std::abs(u); // since it crossed the line
    const double gz = settings_.g.z;
    return z - w * tau + 0.5 * gz * tau * tau > wallTop_; // z(t - tau) = z - w tau + g tau^2/2
}

std::string Simulation::describeMostAccelerated() const {
    std::size_t best = pa_.size();
    double a2 = -1;
    for (std::size_t i = 0; i < pa_.size() && i < ax_.size(); ++i)
        if (pa_.isFluid(i) && ax_[i] * ax_[i] + az_[i] * az_[i] > a2)
            a2 = ax_[i] * ax_[i] + az_[i] * az_[i], best = i;
    if (best == pa_.size()) return "no fluid particle";
    std::ostringstream s;
    s << "particle id " << pa_.id[best] << " at (" << pa_.x[best] << ", " << pa_.z[best]
      << ") has acceleration " << std::sqrt(a2) << " m/s2 and speed "
      << std::hypot(pa_.vx[best], pa_.vz[best]) << " m/s";
    return s.str();
}

} // namespace nami
