#pragma once
// What every hard case of issue #8 must show, read from a finished run's folders: no
// non-finite value, no fluid particle through a wall (past the wall particles' layers:
// beyond a tank wall's surface, or inside a solid of constant/geometryDict, by more than
// wallLayers dx) nor into one (past the line of its first layer of particles, dx/2 inside
// its surface: 'intoWalls'); how far any got in is reported), the particle ledger exact
// (fluid at 0 = fluid at the end + overtopped), the energy budget (postProcessing/energy),
// and the pressure field's checkerboard measure (measurement/PressureNoise) at every
// snapshot.
#include "CaseRunner.hpp"

#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/geometry/SolidShapes.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/measurement/PressureNoise.hpp"
#include "nami/physics/SchemeSettings.hpp"
#include "nami/solver/RestartState.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace test {

struct HardCaseCheck {
    std::size_t snapshots = 0, nonFinite = 0, throughWalls = 0; // particle-snapshots
    std::size_t intoWalls = 0; // particle-snapshots deeper than dx/2 inside a wall
    double maxPenetration = 0; // deepest any fluid particle got past a wall's surface [m]
    double deepestTime = 0, deepestX = 0, deepestZ = 0; // where and when [s, m]
    std::size_t fluidStart = 0, fluidEnd = 0, overtopped = 0;
    double dx = 0, rho0gdx = 0;
    double worstNoise = 0, worstNoiseTime = 0, endNoise = 0; // RMS of the noise [Pa]
    double energyStart = 0, energyMax = 0, energyEnd = 0;    // total [J/m]
    double endTime = 0;
};

// 'each' (optional) sees every snapshot after the first, with its time.
inline HardCaseCheck inspectRun(
    const std::string& dir,
    const std::function<void(double, const nami::Particles&)>& each = nullptr) {
    using namespace nami;
    HardCaseCheck c;
    auto geometry = readDictionary(dir + "/constant/geometryDict", "constant/geometryDict");
    c.dx = geometry->getPositive("dx");
    const Dictionary& tank = geometry->subDict("tank");
    const Vec2 lo = tank.get<Vec2>("min"), hi = tank.get<Vec2>("max");
    const double travel = tank.getNonNegativeOrDefault("paddleTravel", 0.5);
    const auto walls = tank.getOrDefault<std::vector<std::string>>(
        "walls", std::vector<std::string>{"left", "right", "bottom"});
    auto has = [&](const char* w) { return std::find(walls.begin(), walls.end(), w) != walls.end(); };
    std::vector<Polygon> solids;
    if (const Dictionary* sd = geometry->findDict("solids"))
        for (const auto& e : sd->entries())
            solids.push_back(readSolid(*e->dict, dir, lo.z, c.dx));
    auto schemes = readDictionary(dir + "/system/sphSchemes", "system/sphSchemes");
    const SchemeSettings scheme = readSchemeSettings(*schemes, c.dx);
    const Kernel kernel = makeKernel(scheme.kernel, scheme.h);
    const double layers = geometry->getOrDefault<int>(
                              "wallLayers", int(std::ceil(kernelRadius(kernel) / c.dx - 1e-9))) *
                          c.dx;
    auto fluid = readDictionary(dir + "/constant/fluidProperties", "constant/fluidProperties");
    c.rho0gdx = fluid->getPositiveOrDefault("rho0", 1000.0) * 9.81 * c.dx;

    const auto times = listTimeDirectories(dir, "particles.vtu");
    for (std::size_t k = 0; k < times.size(); ++k) {
        const Particles pa = readParticlesVtu(dir + "/" + times[k].name + "/particles.vtu");
        ++c.snapshots;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            const bool finite = std::isfinite(pa.x[i]) && std::isfinite(pa.z[i]) &&
                                std::isfinite(pa.vx[i]) && std::isfinite(pa.vz[i]) &&
                                std::isfinite(pa.rho[i]) && std::isfinite(pa.p[i]);
            if (!finite) ++c.nonFinite;
            if (!pa.isFluid(i) || !finite) continue;
            // Depth past a wall surface (the paddle moves: its side counts from behind it).
            double depth = 0;
            if (has("right")) depth = std::max(depth, pa.x[i] - hi.x);
            if (has("left")) depth = std::max(depth, lo.x - pa.x[i]);
            if (has("paddle")) depth = std::max(depth, lo.x - travel - pa.x[i]);
            if (has("bottom")) depth = std::max(depth, lo.z - pa.z[i]);
            for (const Polygon& s : solids)
                if (s.contains({pa.x[i], pa.z[i]}))
                    depth = std::max(depth, s.distanceToBoundary({pa.x[i], pa.z[i]}));
            if (depth > c.maxPenetration)
                c.maxPenetration = depth, c.deepestTime = times[k].time, c.deepestX = pa.x[i],
                c.deepestZ = pa.z[i];
            if (depth > layers) ++c.throughWalls;
            if (depth > 0.5 * c.dx) ++c.intoWalls;
        }
        if (k == 0) {
            c.fluidStart = pa.count(ParticleType::Fluid);
            continue;
        }
        const PressureNoise noise = measurePressureNoise(pa, kernel, c.dx);
        if (noise.rms > c.worstNoise) c.worstNoise = noise.rms, c.worstNoiseTime = times[k].time;
        if (k + 1 == times.size()) {
            c.endNoise = noise.rms;
            c.fluidEnd = pa.count(ParticleType::Fluid);
            c.endTime = times[k].time;
        }
        if (each) each(times[k].time, pa);
    }
    RestartState last;
    if (!times.empty() && readRestartState(dir + "/" + times.back().name, last))
        c.overtopped = last.overtopped;
    const Series e = column(dir + "/postProcessing/energy/0/energy.dat", 8);
    if (!e.y.empty()) {
        c.energyStart = e.y.front(), c.energyEnd = e.y.back();
        c.energyMax = *std::max_element(e.y.begin(), e.y.end());
    }
    return c;
}

inline void printCheck(const std::string& label, const HardCaseCheck& c) {
    char where[96] = ""; // (none when no particle got past a wall's surface)
    if (c.maxPenetration > 0)
        std::snprintf(where, sizeof where, ", at t = %g s, (%.3f, %.3f) m", c.deepestTime,
                      c.deepestX, c.deepestZ);
    std::printf("%s: to t = %g s, %zu snapshots; non-finite %zu, through a wall %zu, past a "
                "wall's first layer %zu (deepest into a wall %.2f dx%s); ledger %zu = %zu + %zu "
                "overtopped; energy %.6g -> "
                "%.6g J/m (max %+.3g above the start); pressure noise RMS %.3g rho0 g dx at the "
                "end, worst %.3g at t = %g s\n",
                label.c_str(), c.endTime, c.snapshots, c.nonFinite, c.throughWalls, c.intoWalls,
                c.maxPenetration / c.dx, where, c.fluidStart, c.fluidEnd, c.overtopped,
                c.energyStart, c.energyEnd, c.energyMax - c.energyStart, c.endNoise / c.rho0gdx,
                c.worstNoise / c.rho0gdx, c.worstNoiseTime);
}

} // namespace test
