// Simulation's checks of the state between steps (solver/SimulationChecks.cpp): checkState,
// the ledger's count and the time step, which read one summary of the particles made in
// blocks of lanes. Each is asked of small tanks whose fluid particles carry a NaN, an
// infinity, a density out of its band or a place outside the walls, at every position in
// memory (in a block of lanes and in the last, scalar particles), against the answers
// worked out here particle by particle.
#include "nami/solver/Simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace nami;

namespace {
constexpr double dx = 0.02, rho0 = 1000;

SimulationSettings settings() {
    SimulationSettings s;
    s.eos = TaitEos(rho0, 20, 7);
    s.dx = dx;
    s.scheme.h = 2 * dx;
    s.scheme.contactRadius = 0;
    return s;
}

// A tank 0.6 m wide (three layers of wall particles under and beside it) holding a block of
// fluid, at rest with small velocities that differ from particle to particle.
Particles tank(int fluidColumns, int fluidRows) {
    Particles pa;
    const double m = rho0 * dx * dx;
    for (int i = -3; i < 33; ++i)
        for (int k = -3; k < 20; ++k) {
            const bool wall = i < 0 || i >= 30 || k < 0;
            const bool fluid = !wall && i < fluidColumns && k < fluidRows;
            if (wall || fluid)
                pa.add((i + 0.5) * dx, (k + 0.5) * dx, m, rho0,
                       wall ? ParticleType::Wall : ParticleType::Fluid);
        }
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) {
            pa.vx[i] = 0.01 * std::sin(double(i)), pa.vz[i] = 0.02 * std::cos(double(i));
            pa.rho[i] = rho0 * (1 + 1e-4 * std::sin(3.0 * double(i)));
        }
    return pa;
}

double largestFluid(const Particles& pa, double (*of)(const Particles&, std::size_t)) {
    double most = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) most = std::max(most, of(pa, i));
    return most;
}
} // namespace

TEST(StateChecks, SoundTankCountsItsFluidAndStepsOnItsFastestParticle) {
    const Particles pa = tank(17, 11); // 187 fluid particles: the last not a whole block
    Simulation sim(settings(), pa);
    EXPECT_TRUE(sim.checkState().sound());
    EXPECT_EQ(sim.ledger().inDomain, 187u);
    // dt = courant h / (c(rho_max) + |v|_max) (the force criterion, 0.25 sqrt(h / g) at
    // rest, is 40 times as long)
    const double rhoMax = std::max(
        rho0, largestFluid(pa, [](const Particles& p, std::size_t i) { return p.rho[i]; }));
    const double vMax = std::sqrt(largestFluid(pa, [](const Particles& p, std::size_t i) {
        return p.vx[i] * p.vx[i] + p.vz[i] * p.vz[i];
    }));
    const SimulationSettings s = settings();
    const double acoustic = s.courant * s.scheme.h / (s.eos.soundSpeed(rhoMax) + vMax);
    EXPECT_DOUBLE_EQ(sim.stableTimeStep(), acoustic);
}

TEST(StateChecks, EveryUnsoundFluidParticleIsFoundWhereverItLiesInMemory) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Fault {
        const char* what;
        void (*spoil)(Particles&, std::size_t);
        Simulation::StateCheck::Problem problem;
    };
    using Problem = Simulation::StateCheck::Problem;
    static double nanValue, infValue;
    nanValue = nan, infValue = inf;
    const Fault faults[] = {
        {"NaN velocity", [](Particles& p, std::size_t i) { p.vz[i] = nanValue; },
         Problem::NonFinite},
        {"infinite velocity", [](Particles& p, std::size_t i) { p.vx[i] = -infValue; },
         Problem::NonFinite},
        {"NaN density", [](Particles& p, std::size_t i) { p.rho[i] = nanValue; },
         Problem::NonFinite},
        {"dense", [](Particles& p, std::size_t i) { p.rho[i] = 1.31 * rho0; },
         Problem::DensityOutOfBand},
        {"thin", [](Particles& p, std::size_t i) { p.rho[i] = 0.69 * rho0; },
         Problem::DensityOutOfBand},
        {"out through the right wall", [](Particles& p, std::size_t i) { p.x[i] = 5.0; },
         Problem::ThroughAWall},
        {"below the floor", [](Particles& p, std::size_t i) { p.z[i] = -1.0; },
         Problem::ThroughAWall},
    };
    const Particles sound = tank(17, 11);
    int tried = 0;
    for (const Fault& f : faults)
        for (std::size_t i = 0; i < sound.size(); ++i) {
            if (!sound.isFluid(i) || i % 7 != 3) continue; // (every 7th: all lane positions)
            Particles pa = sound;
            f.spoil(pa, i);
            const std::int64_t id = pa.id[i];
            Simulation sim(settings(), pa);
            const Simulation::StateCheck check = sim.checkState();
            ASSERT_FALSE(check.sound()) << f.what << " at particle " << i;
            EXPECT_EQ(check.problem, f.problem) << f.what << ": " << check.message;
            EXPECT_NE(check.message.find("id " + std::to_string(id) + ","), std::string::npos)
                << f.what << ": " << check.message;
            EXPECT_EQ(sim.ledger().inDomain, 187u); // (still counted: removal is not the check's)
            ++tried;
        }
    EXPECT_GT(tried, 7 * 20);
}

TEST(StateChecks, DensityJustInsideTheBandIsSound) {
    Particles pa = tank(9, 5); // 45 fluid particles
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) pa.rho[i] = (i % 2 ? 1.2999 : 0.7001) * rho0;
    Simulation sim(settings(), pa);
    EXPECT_TRUE(sim.checkState().sound()) << sim.checkState().message;
    EXPECT_EQ(sim.ledger().inDomain, 45u);
}
