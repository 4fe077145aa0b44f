// The cell stencil and its visits in blocks of lanes (a vector register's worth of doubles, or as
// many floats): every pair within the search radius is among a particle's candidates exactly once,
// each candidate is taken exactly once (weight 1); every pair is among exactly one of its two
// particles' later candidates, and the bands of one phase write to separate particles; the
// vectorised passes, in double and in single precision, give the sums a plain loop over all
// pairs gives (in double to round-off, in single to float precision), the same to the last
// bit on any number of threads.
#include "ScatteredParticles.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/solver/Interactions.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <type_traits>

using namespace nami;
using nami::test::scattered;

namespace {
// Water (c0 20 m/s, Tait) scattered as scattered() does (ScatteredParticles.hpp), its stencil built
// with a skin as the solver's, its pressures from the equation of state; setWallPressures gives the
// wall particles pressures (and densities) that differ from one another, from their indices.
struct ScatteredWater {
    WendlandC2 kernel{2 * 0.01};
    Particles pa;
    InteractionParams prm;
    CellStencil stencil;
    ScatteredWater(int n, double w, double hgt, unsigned seed, double alpha) {
        const double c0 = 20;
        pa = scattered(n, w, hgt, kernel.radius() * 1.1, seed);
        prm.eos = TaitEos(1000, c0, 7);
        prm.alpha = alpha;
        prm.diffusion = 0.1 * kernel.h * c0;
        stencil.build(pa.x, pa.z, pa.type, kernel.radius() * 1.1);
        updateFluidPressure(pa, prm.eos);
    }
    template <class WallPressure> void setWallPressures(WallPressure wallPressure) {
        for (std::size_t i = 0; i < pa.size(); ++i)
            if (!pa.isFluid(i)) pa.p[i] = wallPressure(i), pa.rho[i] = prm.eos.density(pa.p[i]);
    }
};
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

// (V: the lane type of the blocks, Lanes or FloatLanes)
template <class V> void checkBlocksTakeEachCandidateOnce() {
    const double radius = 0.04;
    for (const int n : {5, 8, 9, 300}) {
        const Particles pa = scattered(n, 0.2, 0.12, radius, 11u + unsigned(n));
        CellStencil stencil;
        stencil.build(pa.x, pa.z, pa.type, radius);
        for (int a = 0; a < n; ++a) {
            std::vector<double> taken(std::size_t(n), 0.0);
            const CellStencil::Runs& runs = stencil.runs(std::size_t(a));
            forEachCandidateBlock<V>(runs, n, [&](int b0, auto weight) {
                using T = decltype(weight);
                const T w = weight; // (a scalar: one candidate; lanes: a block)
                for (int l = 0; l < lanesIn<T>; ++l) {
                    ASSERT_LT(b0 + l, n) << "a block reads past the particles";
                    if constexpr (lanesIn<T> == 1)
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
TEST(CellStencil, BlocksTakeEachCandidateOnce) {
    checkBlocksTakeEachCandidateOnce<Lanes>();
    checkBlocksTakeEachCandidateOnce<FloatLanes>();
}

// Each pair of candidates is visited once, from the particle lower in memory: its later
// blocks take (weight 1) only candidates after it, and between them every pair within
// the radius once; a candidate taken from past a run's end (Runs::openEnded) lies beyond
// the radius. Wide and tall domains, sets of 3 to 1,600 (the end of memory reached by
// blocks of the last particles, and sets smaller than a block), and a layer five cells
// thin (each run a whole line of cells, the next line's first particles beside it).
template <class V> void checkLaterBlocksTakeEachPairOnce() {
    const double radius = 0.04;
    for (const auto& [n, w, hgt] :
         {std::tuple{3, 0.05, 0.05}, std::tuple{9, 0.1, 0.03}, std::tuple{500, 1.0, 0.2},
          std::tuple{900, 0.3, 1.5}, std::tuple{400, 2.0, 0.09}, std::tuple{1600, 0.4, 0.8}}) {
        // particles per cell (of side radius / 2): water has ~4 at h = 2 dx
        const double perCell = n * (radius / 2) * (radius / 2) / (w * hgt);
        const Particles pa = scattered(n, w, hgt, radius, 17u + unsigned(n));
        CellStencil stencil;
        stencil.build(pa.x, pa.z, pa.type, radius);
        std::vector<double> pairs(std::size_t(n) * std::size_t(n), 0.0);
        int openEnded = 0;
        for (int a = 0; a < n; ++a) {
            const CellStencil::Runs& runs = stencil.runs(std::size_t(a));
            openEnded += runs.openEnded;
            auto inRuns = [&](int b) {
                for (int r = 0; r < runs.count; ++r)
                    if (b >= runs.first[r] && b < runs.last[r]) return true;
                return false;
            };
            forEachLaterCandidateBlock<V>(runs, a, n, [&](int b0, auto weight) {
                using T = decltype(weight);
                const T wt = weight;
                for (int l = 0; l < lanesIn<T>; ++l) {
                    ASSERT_LT(b0 + l, n) << "a block reads past the particles";
                    double taken;
                    if constexpr (lanesIn<T> == 1)
                        taken = wt;
                    else
                        taken = wt[l];
                    if (taken == 0) continue;
                    const int b = b0 + l;
                    EXPECT_GT(b, a) << "a later block took a particle before its own";
                    if (!inRuns(b)) {
                        EXPECT_GE(std::hypot(pa.x[a] - pa.x[b], pa.z[a] - pa.z[b]), radius)
                            << "a block past a run's end took " << a << "-" << b;
                    }
                    pairs[std::size_t(a) * std::size_t(n) + std::size_t(b)] += taken;
                }
            });
        }
        // Where the cells hold 1.5 particles or more (water: ~4), most runs are open-ended.
        // (In the sparser sets the maxLaneCount - 1 particles after a run often reach into the
        // next line's first cells: at one particle a cell, 351 of 500 runs are open-ended
        // with four lanes, 15 with AVX-512's eight.)
        if (perCell >= 1.5) {
            EXPECT_GT(openEnded, n / 2) << n << " particles: few open-ended runs";
        }
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b) {
                const double d = std::hypot(pa.x[a] - pa.x[b], pa.z[a] - pa.z[b]);
                const double seen = pairs[std::size_t(a) * std::size_t(n) + std::size_t(b)];
                if (d < radius)
                    EXPECT_EQ(seen, 1.0) << "pair " << a << "-" << b << " at " << d;
                else
                    EXPECT_LE(seen, 1.0);
            }
    }
}
TEST(CellStencil, LaterBlocksTakeEachPairOnce) {
    checkLaterBlocksTakeEachPairOnce<Lanes>();
    checkLaterBlocksTakeEachPairOnce<FloatLanes>();
}

// The bands cover memory in order, and no two bands of one phase touch the same particle
// with any lane of their blocks (taken or weighted 0): their sums can be written at once.
// (Besides scattered sets, stripes: two lines of cells with 70 fluid particles each, then
// one with a single particle at the top, whose blocks reach past the end of the line two
// further on: a band must not end at such a line.)
static Particles stripes(double radius) {
    std::mt19937 random(29);
    const double cell = CellStencil::cellSize(radius);
    std::uniform_real_distribution<double> u(0, 1);
    Particles pa;
    for (int line = 0; line < 30; ++line)
        for (int k = 0; k < (line % 3 == 2 ? 1 : 70); ++k)
            pa.add((line + 0.5) * cell, line % 3 == 2 ? 0.199 : 0.2 * u(random), 0.1, 1000,
                   ParticleType::Fluid);
    CellList cells;
    cells.build(pa.x, pa.z, cell);
    pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
    return pa;
}

template <class V> void checkBandsOfOnePhaseTouchSeparateParticles() {
    const double radius = 0.04;
    for (const auto& [n, w, hgt] :
         {std::tuple{9, 0.1, 0.03}, std::tuple{2000, 2.0, 0.2}, std::tuple{1500, 0.3, 1.5},
          std::tuple{3000, 1.0, 1.0}, std::tuple{0, 0.0, 0.0}}) {
        const Particles pa =
            n > 0 ? scattered(n, w, hgt, radius, 23u + unsigned(n)) : stripes(radius);
        CellStencil stencil;
        stencil.build(pa.x, pa.z, pa.type, radius);
        const std::vector<int>& bands = stencil.bands();
        ASSERT_GE(bands.size(), 2u);
        EXPECT_EQ(bands.front(), 0);
        EXPECT_EQ(bands.back(), int(pa.size()));
        for (std::size_t k = 1; k < bands.size(); ++k)
            EXPECT_LT(bands[k - 1], bands[k]);
        if (pa.size() > 1000) {
            EXPECT_GE(bands.size() - 1, 8u) << pa.size() << " particles";
        }
        const int count = int(pa.size());
        for (int phase = 0; phase < 2; ++phase) {
            std::vector<int> toucher(pa.size(), -1);
            for (std::size_t k = std::size_t(phase); k + 1 < bands.size(); k += 2)
                for (int a = bands[k]; a < bands[k + 1]; ++a) {
                    auto touch = [&](int i) {
                        ASSERT_LT(i, count);
                        int& t = toucher[std::size_t(i)];
                        EXPECT_TRUE(t == -1 || t == int(k))
                            << "particle " << i << " touched by bands " << t << " and " << k;
                        t = int(k);
                    };
                    touch(a);
                    forEachLaterCandidateBlock<V>(
                        stencil.runs(std::size_t(a)), a, count, [&](int b0, auto weight) {
                            for (int l = 0; l < lanesIn<decltype(weight)>; ++l)
                                touch(b0 + l);
                        });
                }
        }
    }
}
TEST(CellStencil, BandsOfOnePhaseTouchSeparateParticles) {
    checkBandsOfOnePhaseTouchSeparateParticles<Lanes>();
    checkBandsOfOnePhaseTouchSeparateParticles<FloatLanes>();
}

// The momentum and density passes (a block of lanes at a time) against the same formulas summed
// pair by pair over all particles in double: the paper's momentum equation and continuity,
// Molteni-Colagrossi diffusion, artificial viscosity. S: the passes' precision; 'tolerance'
// of the largest sum: round-off in double (1e-11), in single what float's 6e-8 a rounding
// makes of some ten operations a term over some sixty terms (~5e-6: 1e-5).
// wallsBelow: as in scattered() (a bed of wall particles, where a wall particle's blocks of
// wall candidates are passed over).
template <class S> void checkPassesEqualAPlainSum(double tolerance, double wallsBelow = -1) {
    const double dx = 0.01, c0 = 20;
    const WendlandC2 kernel(2 * dx);
    const Particles start = scattered(600, 0.3, 0.2, kernel.radius() * 1.1, 5u, wallsBelow);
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
    ParticleFactorsOf<S> factors;
    factors.update(pa, prm.eos, true);
    std::vector<double> ax(pa.size()), az(pa.size()), D(pa.size());
    long contacts = 0;
    computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, true>(
        pa, stencil, kernel, prm, factors, ax, az, contacts);
    DensityRateFactorsOf<S> df;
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
    std::printf("passes (%s) against all pairs: acceleration %.2e of %.2e m/s2, density rate "
                "%.2e of %.2e kg/m3/s\n",
                std::is_same_v<S, float> ? "single" : "double", worstA, scaleA, worstD, scaleD);
    EXPECT_LT(worstA, tolerance * scaleA);
    EXPECT_LT(worstD, tolerance * scaleD);
}
TEST(CellStencil, PassesEqualAPlainSumOverAllPairs) {
    checkPassesEqualAPlainSum<double>(1e-11);
    checkPassesEqualAPlainSum<float>(1e-5);
    checkPassesEqualAPlainSum<double>(1e-11, 0.05);
    checkPassesEqualAPlainSum<float>(1e-5, 0.05);
}

// The wall particles' pressures (updateWallPressure, a block of lanes at a time, the blocks
// with no fluid passed over) against Adami et al.'s sum over all fluid particles: a bed of
// wall particles under scattered water, and walls scattered among it.
TEST(CellStencil, WallPressureEqualsAPlainSumOverTheFluid) {
    for (const double wallsBelow : {0.05, -1.0}) {
        ScatteredWater water(600, 0.3, 0.2, 31u, 0.0);
        if (wallsBelow >= 0) {
            water.pa = scattered(600, 0.3, 0.2, water.kernel.radius() * 1.1, 31u, wallsBelow);
            water.stencil.build(water.pa.x, water.pa.z, water.pa.type, water.kernel.radius() * 1.1);
            updateFluidPressure(water.pa, water.prm.eos);
        }
        Particles& pa = water.pa;
        const Particles before = pa;
        std::vector<double> scratch;
        updateWallPressure(pa, water.stencil, water.kernel, water.prm, 0.0, scratch);
        double worst = 0, scale = 0;
        int walls = 0, pushing = 0;
        for (std::size_t w = 0; w < pa.size(); ++w) {
            if (pa.isFluid(w)) continue;
            double sumW = 0, sumP = 0, sumRz = 0, sumRx = 0;
            for (std::size_t f = 0; f < pa.size(); ++f) {
                if (!before.isFluid(f)) continue;
                const double rx = pa.x[w] - pa.x[f], rz = pa.z[w] - pa.z[f];
                const double W = water.kernel.W(std::hypot(rx, rz));
                sumW += W, sumP += before.p[f] * W;
                sumRx += before.rho[f] * rx * W, sumRz += before.rho[f] * rz * W;
            }
            const double p =
                sumW > 0
                    ? std::max(0.0, (sumP + water.prm.g.x * sumRx + water.prm.g.z * sumRz) / sumW)
                    : 0.0;
            worst = std::max(worst, std::abs(p - pa.p[w]));
            scale = std::max(scale, std::abs(p));
            ++walls, pushing += p > 0;
        }
        std::printf("wall pressure (%s): %d wall particles, %d pushing, %.2e of %.2e Pa\n",
                    wallsBelow >= 0 ? "a bed" : "scattered", walls, pushing, worst, scale);
        EXPECT_GT(pushing, walls / 4); // (a test of something: most walls see water)
        EXPECT_LT(worst, 1e-11 * scale);
    }
}

// Monaghan's momentum form, and the renormalised density gradient summed in the same pass
// (delta-SPH), against plain sums over all pairs; then the delta-SPH density rate.
// Tolerances as above, the gradient's and its rate's ten times looser: the gradient solves
// a 2 x 2 system whose determinant may fall to 0.01 of a full support's (DensityGradientSums).
template <class S>
void checkMonaghanFormAndDensityGradient(double tolerance, double gradientTolerance) {
    ScatteredWater water(700, 0.3, 0.25, 9u, 0.0);
    water.setWallPressures([](std::size_t i) { return 40.0 * double(i % 5); });
    Particles& pa = water.pa;
    const WendlandC2& kernel = water.kernel;
    const InteractionParams& prm = water.prm;
    const CellStencil& stencil = water.stencil;
    ParticleFactorsOf<S> factors;
    factors.update(pa, prm.eos, false);
    const std::size_t n = pa.size();
    std::vector<double> ax(n), az(n), D(n);
    std::vector<S> gx(n), gz(n);
    long contacts = 0;
    computeAcceleration<WendlandC2, MomentumForm::Monaghan, false, true>(
        pa, stencil, kernel, prm, factors, ax, az, contacts, nullptr, nullptr, &gx, &gz);
    DensityRateFactorsOf<S> df;
    df.update(pa, prm.eos, false);
    df.gradRhoX = gx, df.gradRhoZ = gz;
    computeDensityRate<WendlandC2, DiffusionTerm::DeltaSPH>(pa, stencil, kernel, prm, df, D);

    double worstA = 0, scaleA = 0, worstG = 0, scaleG = 0, worstD = 0, scaleD = 0;
    std::vector<double> plainGx(n, 0), plainGz(n, 0);
    for (std::size_t a = 0; a < n; ++a) {
        if (!pa.isFluid(a)) continue;
        double sx = 0, sz = 0;
        DensityGradientSums g;
        for (std::size_t b = 0; b < n; ++b) {
            if (b == a) continue;
            const double rx = pa.x[a] - pa.x[b], rz = pa.z[a] - pa.z[b];
            const double F = kernel.gradFactor(std::hypot(rx, rz));
            const double P = pa.p[a] / (pa.rho[a] * pa.rho[a]) + pa.p[b] / (pa.rho[b] * pa.rho[b]);
            sx += pa.m[b] * P * F * rx, sz += pa.m[b] * P * F * rz;
            if (!pa.isFluid(b)) continue;
            const double FV = F * pa.m[b] / pa.rho[b];
            g.bxx -= FV * rx * rx, g.bxz -= FV * rx * rz, g.bzz -= FV * rz * rz;
            g.sx += (pa.rho[b] - pa.rho[a]) * FV * rx, g.sz += (pa.rho[b] - pa.rho[a]) * FV * rz;
        }
        g.solve(plainGx[a], plainGz[a]);
        worstA =
            std::max({worstA, std::abs(-sx + prm.g.x - ax[a]), std::abs(-sz + prm.g.z - az[a])});
        scaleA = std::max({scaleA, std::abs(sx), std::abs(sz)});
        worstG = std::max({worstG, std::abs(plainGx[a] - gx[a]), std::abs(plainGz[a] - gz[a])});
        scaleG = std::max({scaleG, std::abs(plainGx[a]), std::abs(plainGz[a])});
    }
    for (std::size_t a = 0; a < n; ++a) {
        if (!pa.isFluid(a)) continue;
        double d = 0;
        for (std::size_t b = 0; b < n; ++b) {
            if (b == a) continue;
            const double rx = pa.x[a] - pa.x[b], rz = pa.z[a] - pa.z[b], r2 = rx * rx + rz * rz;
            const double F = kernel.gradFactor(std::sqrt(r2));
            double term = pa.m[b] * ((pa.vx[a] - pa.vx[b]) * rx + (pa.vz[a] - pa.vz[b]) * rz);
            if (pa.isFluid(b)) {
                const double psi = 2 * (pa.rho[b] - pa.rho[a]) + (plainGx[a] + plainGx[b]) * rx +
                                   (plainGz[a] + plainGz[b]) * rz;
                term -= prm.diffusion * psi * r2 / (r2 + 0.01 * kernel.h * kernel.h) * pa.m[b] /
                        pa.rho[b];
            }
            d += term * F;
        }
        worstD = std::max(worstD, std::abs(d - D[a]));
        scaleD = std::max(scaleD, std::abs(d));
    }
    std::printf("(%s) Monaghan form %.2e of %.2e m/s2, density gradient %.2e of %.2e kg/m4, "
                "delta-SPH rate %.2e of %.2e kg/m3/s\n",
                std::is_same_v<S, float> ? "single" : "double", worstA, scaleA, worstG, scaleG,
                worstD, scaleD);
    EXPECT_LT(worstA, tolerance * scaleA);
    EXPECT_LT(worstG, gradientTolerance * scaleG);
    EXPECT_LT(worstD, gradientTolerance * scaleD);
}
TEST(CellStencil, MonaghanFormAndDensityGradientEqualAPlainSum) {
    checkMonaghanFormAndDensityGradient<double>(1e-11, 1e-9);
    checkMonaghanFormAndDensityGradient<float>(1e-5, 1e-4);
}

// The passes give the same sums to the last bit on 1, 2 and 3 threads (each pair's two
// shares arrive at each particle in an order the thread count does not change), in either
// precision S.
template <class S> void checkPassesDoNotDependOnTheThreadCount() {
    ScatteredWater water(3000, 1.0, 0.5, 31u, 0.05);
    const Particles& pa = water.pa;
    const WendlandC2& kernel = water.kernel;
    const InteractionParams& prm = water.prm;
    const CellStencil& stencil = water.stencil;
    const std::size_t n = pa.size();
    auto sums = [&](int threads) {
        omp_set_num_threads(threads);
        ParticleFactorsOf<S> factors;
        factors.update(pa, prm.eos, true);
        std::vector<double> ax(n), az(n), D(n), Dmc(n);
        std::vector<S> gx(n), gz(n);
        long contacts = 0;
        computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, true, true>(
            pa, stencil, kernel, prm, factors, ax, az, contacts, nullptr, nullptr, &gx, &gz);
        DensityRateFactorsOf<S> df;
        df.update(pa, prm.eos);
        df.gradRhoX = gx, df.gradRhoZ = gz;
        computeDensityRate<WendlandC2, DiffusionTerm::DeltaSPH>(pa, stencil, kernel, prm, df, D);
        computeDensityRate<WendlandC2, DiffusionTerm::MolteniColagrossi>(pa, stencil, kernel, prm,
                                                                         df, Dmc);
        return std::vector<std::vector<double>>{
            ax, az, {gx.begin(), gx.end()}, {gz.begin(), gz.end()}, D, Dmc};
    };
    const int before = omp_get_max_threads();
    const auto one = sums(1), two = sums(2), three = sums(3);
    omp_set_num_threads(before);
    ASSERT_GE(stencil.bands().size() - 1, 8u);
    for (std::size_t k = 0; k < one.size(); ++k) {
        EXPECT_EQ(one[k], two[k]) << "sum " << k;
        EXPECT_EQ(one[k], three[k]) << "sum " << k;
    }
}
TEST(CellStencil, PassesDoNotDependOnTheThreadCount) {
    checkPassesDoNotDependOnTheThreadCount<double>();
    checkPassesDoNotDependOnTheThreadCount<float>();
}
