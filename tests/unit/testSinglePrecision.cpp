// The pair passes in single precision where it matters most: water at rest, whose
// acceleration is a balance of large terms (2 p_a Sum_b V_b grad W_ab, hundreds of m/s^2
// deep in the column, against g); and the sphSchemes keyword that chooses the precision.
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/physics/SchemeSettings.hpp"
#include "nami/solver/Interactions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace nami;

namespace {
// A column H = 0.6 m deep, 0.4 m wide, at dx 0.01 on a bed of four wall layers, the
// particles shaken by 0.1 dx, its density hydrostatic (Tait, c0 = 10 sqrt(g H)); the walls'
// pressures extrapolated from the water as the solver does.
struct ColumnAtRest {
    const double dx = 0.01, H = 0.6, g = 9.81;
    WendlandC2 kernel{2 * 0.01};
    Particles pa;
    InteractionParams prm;
    CellStencil stencil;
    ColumnAtRest() {
        prm.eos = TaitEos(1000, 10 * std::sqrt(g * H), 7);
        std::mt19937 random(41);
        std::uniform_real_distribution<double> u(-0.1, 0.1);
        for (int i = 0; i < 40; ++i)
            for (int k = -4; k < 60; ++k) {
                const bool wall = k < 0;
                const double x = (i + 0.5) * dx + (wall ? 0 : u(random) * dx);
                const double z = (k + 0.5) * dx + (wall ? 0 : u(random) * dx);
                const double rho = prm.eos.density(1000 * g * std::max(0.0, H - z));
                pa.add(x, z, 1000 * dx * dx, rho, wall ? ParticleType::Wall : ParticleType::Fluid);
            }
        const double radius = kernel.radius() * 1.1;
        CellList cells;
        cells.build(pa.x, pa.z, CellStencil::cellSize(radius));
        pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
        stencil.build(pa.x, pa.z, pa.type, radius);
        updateFluidPressure(pa, prm.eos);
        std::vector<double> scratch;
        updateWallPressure(pa, stencil, kernel, prm, 0.0, scratch);
    }
    template <class S> std::vector<double> accelerationZ() const {
        ParticleFactorsOf<S> factors;
        factors.update(pa, prm.eos, false);
        std::vector<double> ax(pa.size()), az(pa.size());
        long contacts = 0;
        computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, false>(
            pa, stencil, kernel, prm, factors, ax, az, contacts);
        return az;
    }
};
} // namespace

// Float's 6e-8 a rounding, over the ~60 terms of some 400 m/s^2 each at the bed, leaves
// ~2e-4 m/s^2: the test asks 1e-4 g (1e-3 m/s^2) at every particle, far below what the
// particles' disorder itself makes of the balance (printed).
TEST(SinglePrecision, KeepsTheBalanceOfWaterAtRest) {
    const ColumnAtRest column;
    const std::vector<double> single = column.accelerationZ<float>();
    const std::vector<double> exact = column.accelerationZ<double>();
    double worst = 0, imbalance = 0;
    for (std::size_t i = 0; i < column.pa.size(); ++i) {
        if (!column.pa.isFluid(i)) continue;
        worst = std::max(worst, std::abs(single[i] - exact[i]));
        imbalance = std::max(imbalance, std::abs(exact[i]));
    }
    std::printf("water at rest: single against double precision %.2e m/s2 at worst; the largest "
                "vertical acceleration (double) %.2f m/s2\n",
                worst, imbalance);
    EXPECT_LT(worst, 1e-4 * column.g);
}

TEST(SinglePrecision, ChosenInSphSchemes) {
    auto parse = [](const std::string& text) {
        return readSchemeSettings(*parseDictionary(text, "system/sphSchemes"), 0.02);
    };
    EXPECT_FALSE(parse("scheme paper;").singlePrecision); // double by default
    EXPECT_TRUE(parse("precision single;").singlePrecision);
    EXPECT_FALSE(parse("precision double;").singlePrecision);
    EXPECT_NE(parse("precision single;").describe().find("precision single"), std::string::npos);
    try {
        parse("scheme paper;\nprecision half;");
        FAIL() << "an unknown precision was accepted";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/sphSchemes:2:"), std::string::npos) << what; // file:line
        EXPECT_NE(what.find("precision"), std::string::npos) << what;
        EXPECT_NE(what.find("single"), std::string::npos) << what; // the valid choices
    }
}
