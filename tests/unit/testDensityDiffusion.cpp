// Density diffusion (solver/Interactions.hpp): what each form leaves alone and what it
// removes, on a patch of water with a free surface, particles jittered off the lattice.
//  - the renormalised gradient of the delta-SPH form (Antuono et al. 2010) is exact for any
//    linear density field, at the free surface too, where the kernel is cut off;
//  - so the delta-SPH term leaves every linear field alone (a column at rest, and a
//    horizontal gradient as a wave's crest and trough make), while Molteni-Colagrossi's
//    with its hydrostatic correction leaves only the hydrostatic one alone: at the free
//    surface it diffuses a horizontal gradient (the truncated kernel reads it as curvature);
//  - both take a particle-scale (checkerboard) perturbation down, at a similar rate.
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/physics/SchemeSettings.hpp"
#include "nami/solver/Interactions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace nami;

namespace {
constexpr double dx = 0.02, rho0 = 1000, c0 = 20;

// 30 x 15 particles (a free surface on top at z = 0.3 m, open sides and bottom: the patch's
// edges all read as free surfaces), each moved off the lattice by up to 0.1 dx.
Particles jitteredPatch() {
    Particles pa;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
    for (int i = 0; i < 30; ++i)
        for (int k = 0; k < 15; ++k)
            pa.add((i + 0.5) * dx + jitter(random), (k + 0.5) * dx + jitter(random),
                   rho0 * dx * dx, rho0, ParticleType::Fluid);
    return pa;
}

struct Pass {
    Particles pa;
    WendlandC2 kernel{2 * dx};
    CellStencil stencil;
    InteractionParams prm;
    DensityRateFactors f;
    explicit Pass(Particles p) : pa(std::move(p)) {
        CellList cells;
        cells.build(pa.x, pa.z, CellStencil::cellSize(kernel.radius()));
        pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
        stencil.build(pa.x, pa.z, pa.type, kernel.radius());
        prm.eos = TaitEos(rho0, c0, 7);
        prm.diffusion = 0.1 * kernel.h * c0;
    }
    // Density rate with the velocities at rest: the diffusion term alone.
    std::vector<double> rate(bool deltaSPH) {
        f.update(pa, prm.eos);
        std::vector<double> D(pa.size(), 0);
        if (deltaSPH) { // the gradients come from the momentum pass
            ParticleFactors factors;
            updateFluidPressure(pa, prm.eos);
            factors.update(pa, prm.eos, false);
            std::vector<double> ax(pa.size()), az(pa.size());
            f.gradRhoX.assign(pa.size(), 0), f.gradRhoZ.assign(pa.size(), 0);
            long contacts = 0;
            computeAcceleration<WendlandC2, MomentumForm::EnergyConserving, false, true>(
                pa, stencil, kernel, prm, factors, ax, az, contacts, nullptr, nullptr, &f.gradRhoX,
                &f.gradRhoZ);
            computeDensityRate<WendlandC2, DiffusionTerm::DeltaSPH>(pa, stencil, kernel, prm, f, D);
        } else {
            computeDensityRate<WendlandC2, DiffusionTerm::MolteniColagrossi>(pa, stencil, kernel,
                                                                             prm, f, D);
        }
        return D;
    }
};

double maxAbs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}
} // namespace

TEST(DensityDiffusion, RenormalisedGradientIsExactForALinearFieldUpToTheFreeSurface) {
    Pass pass(jitteredPatch());
    const double gx = 0.8, gz = -3.0; // kg/m^4
    for (std::size_t i = 0; i < pass.pa.size(); ++i)
        pass.pa.rho[i] = rho0 + gx * pass.pa.x[i] + gz * pass.pa.z[i];
    pass.rate(true);
    double worst = 0;
    for (std::size_t i = 0; i < pass.pa.size(); ++i)
        worst = std::max(worst, std::hypot(pass.f.gradRhoX[i] - gx, pass.f.gradRhoZ[i] - gz));
    EXPECT_LT(worst, 1e-9 * std::hypot(gx, gz)) << "at corner and surface particles too";
}

TEST(DensityDiffusion, DeltaSPHLeavesEveryLinearFieldAloneMolteniColagrossiOnlyTheHydrostatic) {
    // A density step of the size of the flume's waves: rho0 g H / c0^2 over a wavelength.
    const double scale = rho0 * 9.81 * 0.1 / (c0 * c0) / 3.0; // kg/m^3 per m
    // The hydrostatic gradient, -g rho / c^2 (what the MC correction removes), and a
    // horizontal one of the same size.
    const double hydro = -9.81 * rho0 / (c0 * c0);
    for (const auto& [name, gx, gz] :
         {std::tuple{"hydrostatic", 0.0, hydro}, std::tuple{"horizontal", scale, 0.0}}) {
        Pass pass(jitteredPatch());
        for (std::size_t i = 0; i < pass.pa.size(); ++i)
            pass.pa.rho[i] = rho0 + gx * pass.pa.x[i] + gz * pass.pa.z[i];
        const double step = std::hypot(gx, gz) * dx; // the density step between neighbours
        const double delta = maxAbs(pass.rate(true)), mc = maxAbs(pass.rate(false));
        // In units of the rate that would remove a neighbour step in one sound-crossing of
        // the kernel (h / c0): what counts as "acting on" the field.
        const double unit = step * c0 / pass.kernel.h;
        std::printf("%s gradient: diffusion rate at most %.3g (delta-SPH), %.3g "
                    "(Molteni-Colagrossi) x step c0/h\n", name, delta / unit, mc / unit);
        EXPECT_LT(delta, 1e-9 * unit) << name;
        if (std::string(name) == "hydrostatic")
            EXPECT_LT(mc, 0.02 * unit); // the correction is first order (Tait's curvature)
        else
            EXPECT_GT(mc, 0.01 * unit); // at the free surface: read as curvature
    }
}

TEST(DensityDiffusion, BothFormsTakeACheckerboardDown) {
    for (bool deltaSPH : {true, false}) {
        Pass pass(jitteredPatch());
        const double amplitude = 0.1; // kg/m^3
        std::vector<double> sign(pass.pa.size());
        for (std::size_t i = 0; i < pass.pa.size(); ++i) {
            const int ix = int(std::floor(pass.pa.x[i] / dx)), iz = int(std::floor(pass.pa.z[i] / dx));
            sign[i] = (ix + iz) % 2 ? 1.0 : -1.0;
            pass.pa.rho[i] = rho0 + amplitude * sign[i];
        }
        const std::vector<double> D = pass.rate(deltaSPH);
        // Interior particles only (3 rows in from every edge: a full kernel): each must be
        // driven back toward rho0, at a rate of the order of amplitude * c0 / h.
        double slowest = 1e300;
        for (std::size_t i = 0; i < pass.pa.size(); ++i) {
            const double x = pass.pa.x[i], z = pass.pa.z[i];
            if (x < 4 * dx || x > 26 * dx || z < 4 * dx || z > 11 * dx) continue;
            slowest = std::min(slowest, -D[i] * sign[i]);
        }
        const double unit = amplitude * c0 / pass.kernel.h;
        std::printf("checkerboard, %s: slowest interior decay rate %.3g x amplitude c0/h\n",
                    deltaSPH ? "delta-SPH" : "Molteni-Colagrossi", slowest / unit);
        EXPECT_GT(slowest, 0.05 * unit);
    }
}

TEST(DensityDiffusion, ItsFormReadFromSphSchemes) {
    auto parse = [](const std::string& text) {
        return readSchemeSettings(*parseDictionary(text, "system/sphSchemes"), dx);
    };
    EXPECT_EQ(parse("densityDiffusion { delta 0.1; }").diffusionModel,
              DiffusionModel::MolteniColagrossi); // the default: results as before
    const SchemeSettings s = parse("densityDiffusion { delta 0.05; model deltaSPH; }");
    EXPECT_EQ(s.diffusionModel, DiffusionModel::DeltaSPH);
    EXPECT_DOUBLE_EQ(s.delta, 0.05);
    EXPECT_NE(s.describe().find("delta 0.05 model deltaSPH"), std::string::npos) << s.describe();
    try {
        parse("\n\ndensityDiffusion { delta 0.1; model antuono; }");
        FAIL() << "an unknown model was accepted";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/sphSchemes:3"), std::string::npos) << what;
        EXPECT_NE(what.find("model"), std::string::npos) << what;
        EXPECT_NE(what.find("deltaSPH"), std::string::npos) << "names the choices: " << what;
    }
}
