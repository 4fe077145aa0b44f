#include "nami/solver/WaveBoundarySetup.hpp"

#include "nami/boundaries/ActiveAbsorption.hpp"
#include "nami/boundaries/DampingZone.hpp"
#include "nami/boundaries/PaddleMotion.hpp"
#include "nami/boundaries/VolumeCompensation.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/physics/LinearWaves.hpp"
#include "nami/solver/RestartState.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace nami {

namespace {
// What a paddle given the wrong depth, or waves the particles cannot carry, would make of
// the run without a word: said at its start (the run goes on).
void warnOfTheWaves(const Dictionary& wm, const Particles& pa, double face, double dx) {
    // The water at the paddle: the fluid within 10 dx of its face.
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i) && pa.x[i] < face + 10 * dx)
            lo = std::min(lo, pa.z[i]), hi = std::max(hi, pa.z[i]);
    const double water = hi >= lo ? hi - lo + dx : 0;
    char what[320];
    if (wm.found("depth") && water > 0) {
        const double given = wm.get<double>("depth");
        if (std::abs(given - water) > std::max(dx, 0.02 * water)) {
            std::snprintf(what, sizeof what,
                          "%g m is not the water's depth at the paddle, %g m "
                          "(its fluid particles): the paddle's motion is made for %g m",
                          given, water, given);
            wm.warn("depth", what);
        }
    }
    if (wm.getOrDefault<std::string>("type", "") != "regular") return;
    const double H = wm.get<double>("waveHeight"), T = wm.get<double>("wavePeriod");
    const double h = wm.getOrDefault<double>("depth", water);
    if (!(h > 0)) return;
    const double L = 2 * M_PI / waveNumber(2 * M_PI / T, h);
    if (L < 10 * dx) {
        std::snprintf(what, sizeof what,
                      "%g s makes waves %.3g m long, %.2g dx: too short "
                      "for the particles to carry (10 dx at the very least)",
                      T, L, L / dx);
        wm.warn("wavePeriod", what);
    }
    if (H < dx) {
        std::snprintf(what, sizeof what,
                      "%g m is %.2g dx, less than one particle "
                      "spacing: the particles hardly resolve it (SPH wave flumes commonly "
                      "use ten or more per height)",
                      H, H / dx);
        wm.warn("waveHeight", what);
    }
}
} // namespace

std::string setUpWaveBoundaries(const std::string& caseDir, Simulation& sim, double depth,
                                const ControlSettings& ctl, const Particles* reference,
                                const RestartState* saved, double rho0) {
    const std::string rel = "constant/waveProperties";
    if (!std::filesystem::exists(caseDir + "/" + rel)) return "";
    auto dict = readDictionary(caseDir + "/" + rel, rel);
    dict->checkKeywords({"wavemaker", "absorption"});
    std::string text;
    if (const Dictionary* wm = dict->findDict("wavemaker")) {
        const Particles& pa = sim.particles();
        if (pa.count(ParticleType::Paddle) == 0)
            dict->fail("wavemaker", "needs paddle particles: put 'paddle' in the tank walls of "
                                    "constant/geometryDict and run particleGen again");
        std::shared_ptr<const PaddleMotion> motion = readPaddleMotion(*wm, depth, caseDir);
        // The paddle may move back only as far as the bed behind it supports the water.
        double face = -1e300, bedStart = 1e300;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.type[i] == int(ParticleType::Paddle)) face = std::max(face, pa.x[i]);
            if (!pa.isFluid(i)) bedStart = std::min(bedStart, pa.x[i]);
        }
        double lo, hi;
        motion->range(ctl.startTime, ctl.endTime, lo, hi);
        const double room =
            face - motion->displacement(sim.time()) - kernelRadius(sim.kernel()) - bedStart;
        if (-lo > room)
            wm->fail("type", "moves the paddle back " + std::to_string(-lo) +
                                 " m, but the bed behind it "
                                 "supports only " +
                                 std::to_string(std::max(room, 0.0)) +
                                 " m: raise paddleTravel in the tank of constant/geometryDict");
        std::unique_ptr<ActiveAbsorption> absorber;
        ActiveAbsorptionSettings as;
        as.depth = wm->getPositiveOrDefault("depth", depth);
        as.g = -sim.settings().g.z;
        const Particles& still = reference ? *reference : pa;
        as.stillWaterLevel = waterSurfaceLevel(still, sim.settings().dx);
        const double dx = sim.settings().dx;
        // Restart state: one sub-dictionary each (a flat 'wavemaker' is the absorber's alone,
        // as files written before the volume compensation existed hold it).
        const Dictionary* state = saved ? saved->wavemakerState() : nullptr;
        const Dictionary* absorberState = state ? state->findDict("activeAbsorption") : nullptr;
        if (state && !absorberState && !state->findDict("volumeCompensation") &&
            !state->entries().empty())
            absorberState = state;
        if (readActiveAbsorption(*wm, kernelRadius(sim.kernel()) + 0.5 * dx, motion->period(),
                                 motion->periodic(), as)) {
            absorber = std::make_unique<ActiveAbsorption>(as, sim.kernel(), rho0, dx);
            if (absorberState) absorber->restoreState(*absorberState);
            text += "Absorption: " + absorber->describe() + "\n";
        }
        std::unique_ptr<VolumeCompensation> compensation;
        VolumeCompensationSettings vs;
        vs.depth = as.depth;
        if (readVolumeCompensation(*wm, motion->period(), vs)) {
            compensation = std::make_unique<VolumeCompensation>(vs);
            if (const Dictionary* st = state ? state->findDict("volumeCompensation") : nullptr)
                compensation->restoreState(*st);
            text += "Volume    : " + compensation->describe() + "\n";
        }
        if (!saved) { // (once every check has passed: a warning is not followed by an error)
            warnOfTheWaves(*wm, still, face, dx);
            if (motion->recordEnd() < ctl.endTime) {
                // (a paddle stopped dead from full speed sends a wave of its own)
                char what[240];
                std::snprintf(what, sizeof what,
                              "names a record that ends at %g s, before endTime %g s: the paddle "
                              "stands still from then on (at %.4g m/s there)",
                              motion->recordEnd(), ctl.endTime,
                              motion->velocity(motion->recordEnd() - 1e-3));
                wm->warn("file", what);
            }
        }
        sim.setPaddle(motion, reference, ctl.startTime, std::move(absorber),
                      std::move(compensation));
        text = "Wavemaker : " + motion->describe() + "\n" + text;
    } else if (dict->found("wavemaker")) {
        dict->fail("wavemaker", "expects a sub-dictionary { type regular|timeSeries; ... }");
    }
    if (const Dictionary* ab = dict->findDict("absorption")) {
        const DampingZone zone = readDampingZone(*ab);
        sim.setDamping(zone);
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "Absorption: damping zone %g <= x <= %g m, strength %g 1/s\n", zone.xStart,
                      zone.xEnd, zone.strength);
        text += buf;
    }
    return text;
}

} // namespace nami
