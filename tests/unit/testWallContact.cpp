// The wall-contact term (physics/PairTerms.hpp): a = (c0^2/r0) (1 - r/r0)^2 away from a
// wall particle closer than r0, and its reading from system/sphSchemes; and the whole
// pass (solver/Interactions.hpp) on one particle sliding off the end of a wall.
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/physics/PairTerms.hpp"
#include "nami/physics/SchemeSettings.hpp"
#include "nami/solver/Interactions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace nami;

namespace {
// |a| from the factor s: a = s (r_a - r_b), so |a| = s r.
double magnitude(double r, double r0, double strength) {
    return wallContactFactor(r * r, r0, strength) * r;
}
// The particles sorted into the cell order the stencil needs, and the stencil built on them.
CellStencil sortedStencil(Particles& pa, double radius) {
    CellList cells;
    cells.build(pa.x, pa.z, CellStencil::cellSize(radius));
    pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
    CellStencil stencil;
    stencil.build(pa.x, pa.z, pa.type, radius);
    return stencil;
}
} // namespace

TEST(WallContact, ActsOnlyCloserThanItsRadiusAndGrowsSmoothlyInward) {
    const double r0 = 0.014, strength = 400.0 / r0; // c0 20 m/s, dx 0.02
    EXPECT_EQ(magnitude(r0, r0, strength), 0.0);
    EXPECT_EQ(magnitude(1.5 * r0, r0, strength), 0.0);
    EXPECT_EQ(magnitude(0.02, r0, strength), 0.0); // the settled spacing dx: never acts there
    EXPECT_EQ(wallContactFactor(0.0, r0, strength), 0.0); // coincident: no direction, no push
    // (1 - r/r0)^2 c0^2 / r0 at a quarter, half and three quarters of the radius
    for (double f : {0.25, 0.5, 0.75})
        EXPECT_NEAR(magnitude(f * r0, r0, strength), strength * (1 - f) * (1 - f),
                    1e-9 * strength);
    double previous = 0;
    for (int k = 99; k >= 1; --k) { // monotone: the closer, the harder
        const double a = magnitude(k * r0 / 100, r0, strength);
        EXPECT_GT(a, previous);
        previous = a;
    }
    // Smooth onset: just inside r0 it is second order in the gap (no jump in force).
    EXPECT_LT(magnitude(0.999 * r0, r0, strength), 2e-6 * strength);
}

TEST(WallContact, StoresTheWorkOfAPotentialThatStopsAnyFlowInTheFlume) {
    // The work to push a particle from r0 to the wall particle, per unit mass, is
    // c0^2 / 3 (integral of (1 - s)^2 over s from 0 to 1, times c0^2): a particle arriving
    // at speed v stops after a depth r0 (1 - (1 - 3 v^2 / (2 c0^2))^(1/3)), ~ r0 v^2 / (2 c0^2).
    const double c0 = 22.0, r0 = 0.7 * 0.025, strength = c0 * c0 / r0;
    const int n = 100000;
    double work = 0;
    for (int k = 0; k < n; ++k) {
        const double r = (k + 0.5) * r0 / n;
        work += magnitude(r, r0, strength) * r0 / n;
    }
    EXPECT_NEAR(work, c0 * c0 / 3, 1e-6 * c0 * c0);
    const double v = 7.0; // the fastest jets of the seawall cases
    const double depth = r0 * (1 - std::cbrt(1 - 3 * v * v / (2 * c0 * c0)));
    EXPECT_LT(depth, 0.1 * r0); // stopped within a tenth of its radius
}

TEST(WallContact, CriticallyDampedWaterThrownAtAWallStopsThereWithoutBouncing) {
    // One fluid particle driven at a wall particle along the line joining them, spring +
    // dashpot integrated by symplectic Euler at the step the sound speed sets
    // (0.2 h / c0, h = 2 dx): it must stop short of the wall particle, and leave (the
    // spring pushes it back out to r0) far slower than it came: water does not bounce.
    // Without the dashpot it leaves at the speed it came (restitution 1); critical damping
    // of a linear spring would give 0, of this one (stiffness growing with the depth, the
    // dashpot tuned to it at each depth) about 0.1: required below a fifth.
    const double dx = 0.025, c0 = 22.0, r0 = 0.7 * dx, strength = c0 * c0 / r0;
    const double rate = 2 * std::sqrt(2 * strength / r0), dt = 0.2 * 2 * dx / c0;
    for (double v0 : {0.5, 2.0, 7.0}) {
        double r = r0, v = -v0, closest = r0;
        for (int k = 0; k < 100000 && r <= r0; ++k) {
            const double r2 = r * r;
            const double a = wallContactFactor(r2, r0, strength) * r -
                             wallContactDamping(r2, r0, rate) * v;
            v += dt * std::max(a, 0.0); // the pass never lets it pull
            r += dt * v;
            closest = std::min(closest, r);
        }
        EXPECT_GT(closest, 0.3 * r0) << "v0 " << v0; // never reaches the wall particle
        EXPECT_GE(v, 0.0) << "v0 " << v0;            // pushed back out ...
        EXPECT_LT(v, 0.2 * v0) << "v0 " << v0;       // ... at a fifth of its speed at most
        std::printf("wall contact, v0 %.1f m/s: closest %.2f r0, restitution %.3f\n", v0,
                    closest / r0, v / v0);
    }
}

// A film running off the end of a wall (the tip of the flare's overhang): one fluid
// particle sliding at 3.5 m/s along a wall of four layers, 0.5 dx from its first row (in
// the contact's reach), gravity pressing it on, pressures zero (only the contact acts),
// the acceleration pass itself with symplectic Euler at the sound speed's step. Where the
// wall ends its normal turns toward the motion: the contact must not turn that into speed.
// Asserted: its energy (kinetic + potential per unit mass) never rises above the start,
// and it never gets closer than 0.3 dx to a wall particle. Before the push was released
// for a particle moving away from the wall, this one left the corner faster than it came.
TEST(WallContact, ThrowsNothingOffTheEndOfAWall) {
    const double dx = 0.01, h = 2 * dx, c0 = 22.1, g = 9.81, dt = 0.2 * h / c0;
    const WendlandC2 kernel(h);
    InteractionParams prm;
    prm.eos = TaitEos(1000, c0, 7);
    prm.g = {0, -g};
    prm.contactRadius = 0.7 * dx;
    prm.contactStrength = c0 * c0 / prm.contactRadius;
    Particles pa;
    for (int i = 0; i < 30; ++i) // the wall ends at x = 0; its surface is z = 0
        for (int k = 0; k < 4; ++k)
            pa.add(-(i + 0.5) * dx, -(k + 0.5) * dx, 1000 * dx * dx, 1000, ParticleType::Wall);
    pa.add(-2 * dx, 0, 1000 * dx * dx, 1000, ParticleType::Fluid);
    pa.vx.back() = 3.5;
    auto energy = [&](std::size_t i) {
        return 0.5 * (pa.vx[i] * pa.vx[i] + pa.vz[i] * pa.vz[i]) + g * pa.z[i];
    };
    const double start = energy(pa.size() - 1);
    double highest = start, closest = 1e9;
    std::vector<double> ax, az;
    ParticleFactors factors;
    for (int step = 0; step < 120; ++step) { // 0.022 s: past the end at ~6 ms
        const CellStencil stencil = sortedStencil(pa, kernel.radius());
        factors.update(pa, prm.eos, false);
        ax.assign(pa.size(), 0), az.assign(pa.size(), 0);
        long contacts = 0;
        computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, false>(
            pa, stencil, kernel, prm, factors, ax, az, contacts);
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (!pa.isFluid(i)) continue;
            pa.vx[i] += dt * ax[i], pa.vz[i] += dt * az[i];
            pa.x[i] += dt * pa.vx[i], pa.z[i] += dt * pa.vz[i];
            highest = std::max(highest, energy(i));
            for (std::size_t w = 0; w < pa.size(); ++w)
                if (!pa.isFluid(w))
                    closest = std::min(closest, std::hypot(pa.x[i] - pa.x[w], pa.z[i] - pa.z[w]));
        }
    }
    std::printf("wall contact, film off the end of a wall: energy at most %+.4f J/kg above the "
                "start (%.4f), closest %.2f dx\n", highest - start, start, closest / dx);
    EXPECT_LE(highest, start + 1e-9 * start) << "the contact threw it off the corner";
    EXPECT_GT(closest, 0.3 * dx);
}

// The pass looks for wall particles only where a particle's stencil holds one
// (CellStencil::wallAmong): a long tank of water at rest beside one wall, pressures 0, every
// third particle of the first column moved to 0.6 dx from the wall's first layer (inside the
// contact's 0.7 dx). Asserted against a search over all pairs: wallAmong says for each particle
// whether a wall particle is among its candidates; the contact pushes exactly the fluid
// particles with a wall particle within 0.7 dx, and every other one feels gravity alone.
TEST(WallContact, ReachesEveryParticleNearAWallWhereverTheWaterIs) {
    const double dx = 0.02, c0 = 20;
    const WendlandC2 kernel(2 * dx);
    InteractionParams prm;
    prm.eos = TaitEos(1000, c0, 7);
    prm.contactRadius = 0.7 * dx;
    prm.contactStrength = c0 * c0 / prm.contactRadius;
    Particles pa;
    for (int i = 0; i < 40; ++i) {
        for (int k = 0; k < 4; ++k) // the wall: its surface x = 0, facing +x
            pa.add(-(k + 0.5) * dx, (i + 0.5) * dx, 1000 * dx * dx, 1000, ParticleType::Wall);
        for (int j = 0; j < 80; ++j) // 1.6 m of water: most of it 10 dx and more from the wall
            pa.add((j == 0 && i % 3 == 0 ? 0.1 : j + 0.5) * dx, (i + 0.5) * dx, 1000 * dx * dx,
                   1000, ParticleType::Fluid);
    }
    const CellStencil stencil = sortedStencil(pa, kernel.radius());
    int withoutWalls = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        bool wall = false;
        const CellStencil::Runs& runs = stencil.runs(i);
        for (int r = 0; r < runs.count; ++r)
            for (int b = runs.first[r]; b < runs.last[r]; ++b)
                wall = wall || !pa.isFluid(std::size_t(b));
        EXPECT_EQ(stencil.wallAmong(i), wall) << "particle " << i;
        withoutWalls += !wall;
    }
    EXPECT_GT(withoutWalls, int(pa.size()) / 2); // most of the water: the path without walls
    ParticleFactors factors;
    factors.update(pa, prm.eos, false);
    std::vector<double> ax(pa.size(), 0), az(pa.size(), 0);
    long contacts = 0;
    computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, false>(
        pa, stencil, kernel, prm, factors, ax, az, contacts);
    long near = 0;
    for (std::size_t a = 0; a < pa.size(); ++a) {
        if (!pa.isFluid(a)) continue;
        bool close = false;
        for (std::size_t w = 0; w < pa.size(); ++w)
            close = close || (!pa.isFluid(w) &&
                              std::hypot(pa.x[a] - pa.x[w], pa.z[a] - pa.z[w]) < prm.contactRadius);
        near += close;
        if (close)
            EXPECT_GT(ax[a], 0.0) << "particle at x = " << pa.x[a] / dx << " dx not pushed off";
        else
            EXPECT_TRUE(ax[a] == prm.g.x && az[a] == prm.g.z)
                << "particle at x = " << pa.x[a] / dx << " dx pushed";
    }
    EXPECT_EQ(near, 14); // rows 0, 3, ..., 39
    EXPECT_EQ(contacts, near);
}

// The pairs' summed push is turned onto the wall's outward normal with its size kept,
// whatever its direction: beside a convex tip's last wall particle it may point along the
// wall or into it (110 degrees from the normal under the flare's overhang at dx 0.04),
// and the particle must still be pushed out. Moving away from the wall, no push.
TEST(WallContact, TurnsThePushOntoTheWallNormalWhateverItsDirection) {
    const double dx = 0.02;
    const WendlandC2 kernel(2 * dx);
    Particles pa;
    for (int i = 0; i < 30; ++i) // a vertical wall, its surface x = 0 facing +x
        for (int k = 0; k < 4; ++k)
            pa.add(-(k + 0.5) * dx, (i + 0.5) * dx, 1000 * dx * dx, 1000, ParticleType::Wall);
    pa.add(0.3 * dx, 15 * dx, 1000 * dx * dx, 1000, ParticleType::Fluid);
    const CellStencil stencil = sortedStencil(pa, kernel.radius());
    int a = 0;
    while (!pa.isFluid(std::size_t(a)))
        ++a;
    const double pi = std::acos(-1.0);
    for (double degrees : {0.0, 60.0, 110.0, 180.0}) {
        const double size = 35.0, angle = degrees * pi / 180;
        double cx = size * std::cos(angle), cz = size * std::sin(angle);
        projectOnWallNormal(a, pa.x.data(), pa.z.data(), pa.type.data(), stencil, kernel, -0.5, 0.0,
                            cx, cz); // approaching the wall
        EXPECT_NEAR(cx, size, 1e-9 * size) << degrees << " degrees from the normal";
        EXPECT_NEAR(cz, 0.0, 1e-9 * size) << degrees << " degrees from the normal";
        cx = size * std::cos(angle), cz = size * std::sin(angle);
        projectOnWallNormal(a, pa.x.data(), pa.z.data(), pa.type.data(), stencil, kernel, 0.5, 0.0,
                            cx, cz); // leaving it
        EXPECT_EQ(cx, 0.0);
        EXPECT_EQ(cz, 0.0);
    }
}

TEST(WallContact, ReadFromSphSchemes) {
    const double dx = 0.02;
    auto parse = [&](const std::string& text) {
        return readSchemeSettings(*parseDictionary(text, "system/sphSchemes"), dx);
    };
    EXPECT_DOUBLE_EQ(parse("scheme paper;").contactRadius, 0.7); // on by default
    EXPECT_DOUBLE_EQ(parse("wallContact yes;").contactRadius, 0.7);
    EXPECT_DOUBLE_EQ(parse("wallContact no;").contactRadius, 0.0);
    EXPECT_DOUBLE_EQ(parse("wallContact { radius 0.5; }").contactRadius, 0.5);
    EXPECT_NE(parse("wallContact no;").describe().find("wallContact off"), std::string::npos);
    try {
        parse("\nwallContact { radius 1.2; }");
        FAIL() << "a radius beyond dx was accepted";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/sphSchemes"), std::string::npos) << what;
        EXPECT_NE(what.find("radius"), std::string::npos) << what;
    }
    EXPECT_ANY_THROW(parse("wallContact { range 0.5; }"));
    EXPECT_ANY_THROW(parse("wallContact maybe;"));
}

// A drop alone over a wall (no fluid particle within its kernel) is at the air's pressure,
// whatever density it kept: at 0.83 rho0 its equation-of-state pressure (-53 kPa at
// c0 22.6 m/s) would pull it into the wall's layers with tens of g. Only the walls' push
// (their pressure, 0 here: no water to extrapolate from) and gravity act on it.
TEST(WallContact, ADropInTensionIsNotDrawnIntoTheWall) {
    const double dx = 0.04, c0 = 22.6, g = 9.81;
    const WendlandC2 kernel(2 * dx);
    InteractionParams prm;
    prm.eos = TaitEos(1000, c0, 7);
    prm.contactRadius = 0.7 * dx, prm.contactStrength = c0 * c0 / prm.contactRadius;
    Particles pa;
    for (int i = 0; i < 20; ++i) // a crest: its surface at z = 0
        for (int k = 0; k < 4; ++k)
            pa.add((i + 0.5) * dx, -(k + 0.5) * dx, 1000 * dx * dx, 1000, ParticleType::Wall);
    pa.add(10.2 * dx, -0.5 * dx + 0.8 * dx, 1000 * dx * dx, 833, ParticleType::Fluid);
    const CellStencil stencil = sortedStencil(pa, kernel.radius());
    updateFluidPressure(pa, prm.eos);
    std::size_t drop = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i))
            drop = i;
        else
            pa.p[i] = 0, pa.rho[i] = 1000;
    ASSERT_LT(pa.p[drop], -5e4);
    ParticleFactors factors;
    factors.update(pa, prm.eos, false);
    std::vector<double> ax(pa.size()), az(pa.size());
    long contacts = 0;
    computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, false>(
        pa, stencil, kernel, prm, factors, ax, az, contacts);
    std::printf("drop at 0.83 rho0, 0.3 dx over the wall's surface: a = (%.3g, %.3g) m/s2\n",
                ax[drop], az[drop]);
    EXPECT_NEAR(az[drop], -g, 1e-9);
    EXPECT_NEAR(ax[drop], 0.0, 1e-9);
}
