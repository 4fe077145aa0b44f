// Simulation's checks of its own state, run every step: whether any fluid particle has
// gone unsound (non-finite, out through a wall, density out of its plausible band), which
// are stray splash (findStraySplash, for removeStraySplash), and the particle to name when
// the time step collapses.
#include "nami/solver/Simulation.hpp"

#include "nami/core/Lanes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <type_traits>

namespace nami {

namespace {
// The types of a block of laneCount particles.
typedef int TypeLanes __attribute__((vector_size(laneCount * sizeof(int))));
// Whether the particles from 'type' on are fluid: a bool for one (T double), lane masks for
// a block (T Lanes).
template <class T> inline auto fluidAt(const int* type) {
    if constexpr (lanesIn<T> == 1) {
        return *type == 0;
    } else {
        TypeLanes t;
        std::memcpy(&t, type, sizeof t);
        return __builtin_convertvector(t == 0, LaneMask);
    }
}
// The summary's sums over one particle (T double) or a block of them (T Lanes), lane by lane.
template <class T> struct SummaryLanes {
    T maxMove2{}, maxRho{}, maxV2{}, suspects{}, overTheWalls{}, fluid{};
};
} // namespace

// The summary's loop, in blocks of lanes (one vector instruction for laneCount particles;
// written per particle, the compiler left the loop scalar, its tests branches: 3.3 ns a
// particle against 1.0), the last particles one by one. Its tests are checkState's first look, by
// comparisons alone (no division; this runs every step): a density band a little narrower than
// health()'s in checkState, so that every particle that calls unsound is counted here too; v - v ==
// 0 is std::isfinite(v). The largest values taken as maxLanes(value, largest so far): a NaN never
// replaces a number, as in std::max(largest, value). The paddle's particles are walls: only the
// fluid's moves are taken (the fixed walls' are 0).
Simulation::StateSummary
Simulation::summarise(int begin, int end, const int* __restrict type, const double* __restrict x,
                      const double* __restrict z, const double* __restrict xBuild,
                      const double* __restrict zBuild, const double* __restrict vx,
                      const double* __restrict vz, const double* __restrict rho,
                      const double bounds[8]) {
    const double lo = bounds[0], hi = bounds[1], x0 = bounds[2], x1 = bounds[3], z0 = bounds[4];
    const double wallsX0 = bounds[5], wallsX1 = bounds[6], top = bounds[7];
    auto add = [&](int i, auto& sums) __attribute__((always_inline)) {
        using T = std::decay_t<decltype(sums.maxRho)>;
        const auto fluid = fluidAt<T>(type + i);
        const T xi = loadLanes<T>(x + i), zi = loadLanes<T>(z + i), r = loadLanes<T>(rho + i);
        const T u = loadLanes<T>(vx + i), w = loadLanes<T>(vz + i);
        const T dx = xi - loadLanes<T>(xBuild + i), dz = zi - loadLanes<T>(zBuild + i);
        const T zero{}, one = splat<T>(1);
        sums.maxMove2 = maxLanes(select(fluid, dx * dx + dz * dz, zero), sums.maxMove2);
        sums.maxRho = maxLanes(select(fluid, r, zero), sums.maxRho);
        sums.maxV2 = maxLanes(select(fluid, u * u + w * w, zero), sums.maxV2);
        const auto plausible = (zi - zi == zero) & (u - u == zero) & (w - w == zero) &
                               (xi >= splat<T>(x0)) & (xi <= splat<T>(x1)) & (zi >= splat<T>(z0)) &
                               (r > splat<T>(lo)) & (r < splat<T>(hi));
        sums.suspects += select(fluid & (plausible == 0), one, zero);
        sums.overTheWalls += select(fluid & ((xi < splat<T>(wallsX0)) | (xi > splat<T>(wallsX1))) &
                                        (zi > splat<T>(top)),
                                    one, zero);
        sums.fluid += select(fluid, one, zero);
    };
    SummaryLanes<Lanes> block;
    SummaryLanes<double> tail; // (the last particles, then everything)
    int i = begin;
    for (; i + laneCount <= end; i += laneCount)
        add(i, block);
    for (; i < end; ++i)
        add(i, tail);
    for (int l = 0; l < laneCount; ++l) {
        tail.maxMove2 = maxLanes(block.maxMove2[l], tail.maxMove2);
        tail.maxRho = maxLanes(block.maxRho[l], tail.maxRho);
        tail.maxV2 = maxLanes(block.maxV2[l], tail.maxV2);
        tail.suspects += block.suspects[l], tail.overTheWalls += block.overTheWalls[l];
        tail.fluid += block.fluid[l];
    }
    StateSummary s;
    s.maxMove2 = tail.maxMove2, s.maxRho = tail.maxRho, s.maxV2 = tail.maxV2;
    s.suspects = long(tail.suspects), s.overTheWalls = long(tail.overTheWalls);
    s.fluid = long(tail.fluid);
    return s;
}

Simulation::StateSummary Simulation::summaryOver(int begin, int end) const {
    const double rho0 = settings_.eos.rho0;
    const double bounds[8] = {0.7 * rho0 * (1 + 1e-9),
                              1.3 * rho0 * (1 - 1e-9),
                              domainX0_,
                              domainX1_,
                              domainZ0_,
                              wallsX0_,
                              wallsX1_,
                              wallTop_};
    const bool built = listValid_ && xBuild_.size() == pa_.size();
    const int* type = pa_.type.data();
    const double *x = pa_.x.data(), *z = pa_.z.data(), *vx = pa_.vx.data(), *vz = pa_.vz.data();
    const double* rho = pa_.rho.data();
    const double* xb = built ? xBuild_.data() : x; // (no build: no moves to take)
    const double* zb = built ? zBuild_.data() : z;
    return summarise(begin, end, type, x, z, xb, zb, vx, vz, rho, bounds);
}

Simulation::StateSummary Simulation::StateSummary::with(const StateSummary& b) const {
    StateSummary a = *this;
    a.maxMove2 = std::max(a.maxMove2, b.maxMove2);
    a.maxRho = std::max(a.maxRho, b.maxRho), a.maxV2 = std::max(a.maxV2, b.maxV2);
    a.suspects += b.suspects, a.overTheWalls += b.overTheWalls, a.fluid += b.fluid;
    return a;
}

void Simulation::keepSummary(const StateSummary& all) const {
    summary_ = all;
    summary_.maxRho =
        std::max(settings_.eos.rho0, all.maxRho); // (the time step's: rho0 at the least)
    summaryValid_ = true;
}

const Simulation::StateSummary& Simulation::summary() const {
    if (summaryValid_) return summary_;
    const int n = int(pa_.size());
    keepSummary(reduceOverThreads<StateSummary>(
        [&](int t, int threads) {
            const auto [begin, end] = particleRange(&stencil_, n, t, threads);
            return summaryOver(begin, end);
        },
        [](const StateSummary& a, const StateSummary& b) { return a.with(b); }));
    return summary_;
}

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
    // First whether any fluid particle may be unsound, by comparisons alone (the
    // summary's: no division), and which are beyond the walls' outer line above their top
    // (rare): each such particle is remembered as gone over the walls (wentOverTheWalls).
    const StateSummary& found = summary();
    const long suspects = found.suspects;
    if (found.overTheWalls > 0)
        for (std::size_t i = 0; i < pa_.size(); ++i) {
            const double x = pa_.x[i];
            if (pa_.isFluid(i) && (x < wallsX0_ || x > wallsX1_) && pa_.z[i] > wallTop_)
                seenOverTheWalls_.insert(pa_.id[i]);
        }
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
