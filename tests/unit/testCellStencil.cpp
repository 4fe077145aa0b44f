// The cell stencil and its eight-lane visits: every pair within the search radius is among
// a particle's candidates exactly once, each candidate is taken exactly once (weight 1),
// and the vectorised passes give the sums a plain loop over all pairs gives.
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/solver/Interactions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

using namespace nami;

namespace {
// n particles scattered over w x hgt (some of them wall particles), sorted into the
// stencil's cell order for search radius 'radius'.
Particles scattered(int n, double w, double hgt, double radius, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> ux(0, w), uz(0, hgt), u(-1, 1);
    Particles pa;
    for (int i = 0; i < n; ++i) {
        const bool wall = i % 5 == 0;
        pa.add(ux(random), uz(random), 1000 * 0.01 * 0.01 * (1 + 0.1 * u(random)),
               1000 * (1 + 0.01 * u(random)), wall ? ParticleType::Wall : ParticleType::Fluid);
        pa.vx.back() = u(random), pa.vz.back() = u(random);
    }
    CellList cells;
    cells.build(pa.x, pa.z, CellStencil::cellSize(radius));
    pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
    return pa;
}
} // namespace

TEST(CellStencil, HoldsEveryPairWithinTheRadiusOnce) {
    const double radius = 0.04;
    // Wide and tall domains (cells numbered along either side first), sets of 3 to 2,000.
    for (const auto& [n, w, hgt] : {std::tuple{3, 0.05, 0.05}, std::tuple{7, 0.1, 0.03},
                                    std::tuple{500, 1.0, 0.2}, std::tuple{900, 0.3, 1.5}}) {
        const Particles pa = scattered(n, w, hgt, radius, unsigned(n));
        CellStencil stencil;
        stencil.build(pa.x, pa.z, pa.type, radius);
        for (int a = 0; a < n; ++a) {
            std::vector<int> seen(std::size_t(n), 0);
            const CellStencil::Runs& runs = stencil.runs(std::size_t(a));
            for (int r = 0; r < runs.count; ++r)
                for (int b = runs.first[r]; b < runs.last[r]; ++b)
                    ++seen[std::size_t(b)];
            for (int b = 0; b < n; ++b) {
                const double d = std::hypot(pa.x[a] - pa.x[b], pa.z[a] - pa.z[b]);
                if (d < radius)
                    EXPECT_EQ(seen[std::size_t(b)], 1) << "pair " << a << "-" << b << " at " << d;
                else
                    EXPECT_LE(seen[std::size_t(b)], 1);
            }
            EXPECT_EQ(stencil.fluidWeight()[a], pa.isFluid(std::size_t(a)) ? 1.0 : 0.0);
        }
    }
}

TEST(CellStencil, BlocksTakeEachCandidateOnce) {
    const double radius = 0.04;
    for (const int n : {5, 8, 9, 300}) {
        const Particles pa = scattered(n, 0.2, 0.12, radius, 11u + unsigned(n));
        CellStencil stencil;
        stencil.build(pa.x, pa.z, pa.type, radius);
        for (int a = 0; a < n; ++a) {
            std::vector<double> taken(std::size_t(n), 0.0);
            const CellStencil::Runs& runs = stencil.runs(std::size_t(a));
            forEachCandidateBlock(runs, n, [&](int b0, auto weight) {
                using T = decltype(weight);
                const T w = weight; // (a double: one candidate; Lanes: eight)
                for (int l = 0; l < (std::is_same_v<T, double> ? 1 : laneCount); ++l) {
                    ASSERT_LT(b0 + l, n) << "a block reads past the particles";
                    if constexpr (std::is_same_v<T, double>)
                        taken[std::size_t(b0)] += w;
                    else
                        taken[std::size_t(b0 + l)] += w[l];
                }
            });
            std::vector<double> expected(std::size_t(n), 0.0);
            for (int r = 0; r < runs.count; ++r)
                for (int b = runs.first[r]; b < runs.last[r]; ++b)
                    expected[std::size_t(b)] = 1;
            EXPECT_EQ(taken, expected) << "particle " << a << " of " << n;
        }
    }
}

// The momentum and density passes (eight lanes at a time) against the same formulas summed
// pair by pair over all particles: the paper's momentum equation and continuity,
// Molteni-Colagrossi diffusion, artificial viscosity.
TEST(CellStencil, PassesEqualAPlainSumOverAllPairs) {
    const double dx = 0.01, c0 = 20;
    const WendlandC2 kernel(2 * dx);
    const Particles start = scattered(600, 0.3, 0.2, kernel.radius() * 1.1, 5u);
    Particles pa = start;
    InteractionParams prm;
    prm.eos = TaitEos(1000, c0, 7);
    prm.alpha = 0.05;
    prm.diffusion = 0.1 * kernel.h * c0;
    CellStencil stencil;
    stencil.build(pa.x, pa.z, pa.type, kernel.radius() * 1.1); // with a skin, as the solver
    updateFluidPressure(pa, prm.eos);
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!pa.isFluid(i)) pa.p[i] = 50.0 * double(i % 7), pa.rho[i] = prm.eos.density(pa.p[i]);
    ParticleFactors factors;
    factors.update(pa, prm.eos, true);
    std::vector<double> ax(pa.size()), az(pa.size()), D(pa.size());
    long contacts = 0;
    computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, true>(
        pa, stencil, kernel, prm, factors, ax, az, contacts);
    DensityRateFactors df;
    df.update(pa, prm.eos);
    computeDensityRate<WendlandC2, DiffusionTerm::MolteniColagrossi>(pa, stencil, kernel, prm, df,
                                                                     D);

    double worstA = 0, worstD = 0, scaleA = 0, scaleD = 0;
    for (std::size_t a = 0; a < pa.size(); ++a) {
        if (!pa.isFluid(a)) continue;
        double sx = 0, sz = 0, d = 0;
        for (std::size_t b = 0; b < pa.size(); ++b) {
            if (b == a) continue;
            const double rx = pa.x[a] - pa.x[b], rz = pa.z[a] - pa.z[b], r2 = rx * rx + rz * rz;
            const double F = kernel.gradFactor(std::sqrt(r2));
            const double ci = prm.eos.soundSpeed(pa.rho[a]), cj = prm.eos.soundSpeed(pa.rho[b]);
            double P = (pa.p[a] + pa.p[b]) / (pa.rho[a] * pa.rho[b]);
            const double vr = (pa.vx[a] - pa.vx[b]) * rx + (pa.vz[a] - pa.vz[b]) * rz;
            if (pa.isFluid(b) && vr < 0) {
                const double mu = kernel.h * vr / (r2 + 0.01 * kernel.h * kernel.h);
                P += -prm.alpha * 0.5 * (ci + cj) * mu / (0.5 * (pa.rho[a] + pa.rho[b]));
            }
            sx += pa.m[b] * P * F * rx, sz += pa.m[b] * P * F * rz;
            double term = pa.m[b] * vr;
            if (pa.isFluid(b)) {
                const double hydro =
                    0.5 * 9.81 * rz * (pa.rho[a] / (ci * ci) + pa.rho[b] / (cj * cj));
                term -= 2 * prm.diffusion * (pa.rho[b] - pa.rho[a] - hydro) * r2 /
                        (r2 + 0.01 * kernel.h * kernel.h) * pa.m[b] / pa.rho[b];
            }
            d += term * F;
        }
        worstA =
            std::max({worstA, std::abs(-sx + prm.g.x - ax[a]), std::abs(-sz + prm.g.z - az[a])});
        worstD = std::max(worstD, std::abs(d - D[a]));
        scaleA = std::max({scaleA, std::abs(sx), std::abs(sz)});
        scaleD = std::max(scaleD, std::abs(d));
    }
    std::printf("passes against all pairs: acceleration %.2e of %.2e m/s2, density rate %.2e of "
                "%.2e kg/m3/s\n",
                worstA, scaleA, worstD, scaleD);
    EXPECT_LT(worstA, 1e-11 * scaleA);
    EXPECT_LT(worstD, 1e-11 * scaleD);
}
