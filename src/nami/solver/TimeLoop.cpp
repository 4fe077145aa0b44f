#include "nami/solver/TimeLoop.hpp"

#include "nami/core/InputError.hpp"
#include "nami/core/Lanes.hpp"
#include "nami/core/MemoryPolicy.hpp"
#include "nami/core/ThreadTeam.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/core/Version.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/io/PvdIndex.hpp"
#include "nami/io/TableFile.hpp"
#include "nami/particles/ParticleSnapshot.hpp"
#include "nami/solver/CaseSettings.hpp"
#include "nami/solver/FunctionObject.hpp"
#include "nami/solver/RestartState.hpp"
#include "nami/solver/StopRequests.hpp"
#include "nami/solver/WaveBoundarySetup.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <omp.h>
#include <stdexcept>

namespace nami {

namespace {

// Scheduled times t0 + k * interval, compared with a tolerance so round-off in the
// accumulated time never skips or doubles one.
// The schedule is anchored at the case's startTime, also on a restart, so a restarted run
// writes at exactly the times the uninterrupted one does.
struct Schedule {
    double start, interval;
    long next = 1;
    Schedule(double anchor, double every, double now) : start(anchor), interval(every) {
        advance(now);
    }
    double nextTime() const { return start + double(next) * interval; }
    bool due(double t) const { return t >= nextTime() - 1e-9 * std::max(1.0, std::fabs(t)); }
    void advance(double t) {
        while (due(t))
            ++next;
    }
};

// A complete time folder: the restart state first, then the particles (a folder counts
// as written once particles.vtu is there), then the ParaView index. Each file atomically.
// Particles are written in id order: the same state gives the same file, whatever their
// order in memory.
void writeTime(const std::string& caseDir, const Particles& particles, const RestartState& state,
               const NeighbourOrigin& origin) {
    const std::string dir = caseDir + "/" + timeName(state.time);
    std::filesystem::create_directories(dir);
    writeRestartState(dir, state);
    writeNeighbourOrigin(dir, origin);
    const std::vector<std::size_t> order = particles.idOrder();
    writeParticlesVtu(dir + "/particles.vtu", particles, {state.time, state.step}, &order);
    writePvdIndex(caseDir);
}

RestartState captureState(const Simulation& sim, long step,
                          const std::vector<std::unique_ptr<FunctionObject>>& functions) {
    RestartState s;
    s.time = sim.time();
    s.step = step;
    s.maxAcceleration = sim.maxAcceleration();
    const Simulation::Ledger l = sim.ledger();
    s.initialFluid = l.initial, s.overtopped = l.overtopped, s.removedOther = l.removedOther;
    s.removedOverWalls = sim.removedOverWalls();
    s.wavemaker = sim.wavemakerStateEntries();
    for (const auto& f : functions) {
        const std::string entries = f->stateEntries();
        if (entries.empty()) continue;
        s.functionObjects += "    " + f->name() + "\n    {\n";
        std::size_t from = 0;
        while (from < entries.size()) { // indent each line
            const std::size_t to = entries.find('\n', from);
            s.functionObjects += "        " + entries.substr(from, to - from) + "\n";
            from = to == std::string::npos ? entries.size() : to + 1;
        }
        s.functionObjects += "    }\n";
    }
    return s;
}

std::string clockString(double seconds) {
    const long s = long(seconds + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

std::string nowString() {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    return buf;
}

// What to try when checkState finds the state unsound ('stabilise': the scheme options
// that would steady this case).
std::string unsoundStateHint(Simulation::StateCheck::Problem problem, const std::string& stabilise,
                             bool removeStraySplash) {
    using Problem = Simulation::StateCheck::Problem;
    switch (problem) {
    case Problem::OverTheWalls:
        return "Raise the walls (the tank's max in constant/geometryDict) above the splash, or "
               "collect the water that goes over them with an overtopping function object.";
    case Problem::ThroughAWall:
        return "Look for a gap in the walls of constant/geometryDict (an open end needs an "
               "overtopping function object to collect the water); if it was pushed through "
               "one, try " +
               stabilise + ".";
    case Problem::DensityOutOfBand:
        return "Try " + stabilise +
               (removeStraySplash ? "."
                                  : " (a splash or film particle alone: removeStraySplash yes; "
                                    "in system/controlDict).");
    case Problem::NonFinite:
    case Problem::None:
        break;
    }
    return "Try " + stabilise + ".";
}

} // namespace

RunSummary runCase(const std::string& caseDir, const RunOptions& opt) {
    CaseDictionaries dicts = readCaseDictionaries(caseDir);
    ControlSettings ctl = readControlSettings(*dicts.controlDict);
    const bool quiet = opt.verbosity == Verbosity::Quiet;
    const bool verbose = opt.verbosity == Verbosity::Verbose;

    // Initial state: 0/ (or the newest complete time folder for startFrom latestTime).
    const std::string initialDir = caseDir + "/" + timeName(ctl.startTime);
    const std::string initialPath = initialDir + "/particles.vtu";
    std::string startDir = initialDir;
    const auto times = listTimeDirectories(caseDir, "particles.vtu");
    const bool later = !times.empty() && times.back().time > ctl.startTime + 1e-9;
    if (ctl.startFrom == "latestTime" && later) startDir = caseDir + "/" + times.back().name;
    if (ctl.startFrom != "latestTime" && times.size() && times.back().time > ctl.endTime + 1e-9)
        std::fprintf(stderr, // (never removed here: they are the user's)
                     "Warning: time folders of an earlier run lie after endTime %g s (up to "
                     "%s/): this run does not reach them, they stay, and in particles.pvd; "
                     "remove them first (the case's Allclean) for this run's results alone\n",
                     ctl.endTime, times.back().name.c_str());
    const bool restart = startDir != initialDir;
    const std::string startPath = startDir + "/particles.vtu";
    if (!std::filesystem::exists(startPath))
        throw InputError(startPath + ": initial particle file not found (run particleGen first)");
    ParticleFileInfo info;
    Particles particles = readParticlesVtu(startPath, &info);
    if (particles.count(ParticleType::Fluid) == 0)
        throw InputError(startPath + ": holds no fluid particles");
    RestartState saved;
    const bool haveState = restart && readRestartState(startDir, saved);
    if (haveState && (saved.step != info.step || saved.time != info.time))
        throw InputError(startDir + "/uniform/time: time " + exactNumber(saved.time) + ", step " +
                         std::to_string(saved.step) + " do not match particles.vtu's " +
                         exactNumber(info.time) + ", " + std::to_string(info.step) +
                         ": the folder was not written by one run; remove it to restart from "
                         "the one before");
    if (restart && !haveState)
        std::fprintf(stderr,
                     "Warning: %s has no uniform/time: the ledger and the function objects' "
                     "counts start afresh at t = %g s\n",
                     startDir.c_str(), info.time);

    // The sound speed derives from the initial water depth, also on a restart; the paddle's
    // rest positions come from the initial state too.
    Particles initialFromZero;
    if (restart && std::filesystem::exists(initialPath))
        initialFromZero = readParticlesVtu(initialPath);
    const Particles& ref = initialFromZero.size() ? initialFromZero : particles;

    FluidProperties fluid;
    {
        // rho0 is needed for dx, and dx for the depth: read rho0 first.
        const double rho0 = dicts.fluidProperties->getPositiveOrDefault("rho0", 1000.0);
        const double dx = spacingFromMass(ref, rho0);
        fluid = readFluidProperties(*dicts.fluidProperties, waterDepth(ref, dx));
    }
    SimulationSettings s;
    s.eos = TaitEos(fluid.rho0, fluid.c0, fluid.gamma);
    s.g = fluid.g;
    s.dx = spacingFromMass(ref, fluid.rho0);
    warnOfAnotherGeometrySpacing(caseDir, s.dx, initialFromZero.size() ? initialPath : startPath);
    s.scheme = readSchemeSettings(*dicts.sphSchemes, s.dx);
    s.courant = ctl.maxCourant;
    if (const double step = ctl.maxCourant * s.scheme.h / fluid.c0;
        ctl.adjustTimeStep && ctl.writeInterval < 0.5 * step) { // (it crawled at 1e-9 s steps)
        char what[240];
        std::snprintf(what, sizeof what,
                      "%g s is below half the time step (about %.3g s, maxCourant h / c0): the "
                      "step would be cut to land on every write, a folder each",
                      ctl.writeInterval, step);
        dicts.controlDict->fail("writeInterval", what);
    }

    const double t0 = restart ? info.time : ctl.startTime;
    long step = restart ? info.step : 0;
    if (restart && t0 >= ctl.endTime) {
        char what[320]; // (a finished case run again, or endTime lowered since)
        std::snprintf(what, sizeof what,
                      "%g s is not after the time the run starts from, %g s (%s, startFrom "
                      "latestTime): nothing to run; raise endTime to go on",
                      ctl.endTime, t0, startDir.c_str());
        dicts.controlDict->warn("endTime", what);
    }
    const double depth = waterDepth(ref, s.dx);
    const Particles* paddleReference = initialFromZero.size() ? &initialFromZero : nullptr;

    Simulation sim(s, std::move(particles));
    sim.setTime(t0);
    if (haveState) {
        sim.setMaxAcceleration(saved.maxAcceleration);
        sim.setLedgerHistory(saved.initialFluid, saved.overtopped, saved.removedOther,
                             saved.removedOverWalls);
    }
    const std::string wavemakerText = setUpWaveBoundaries(
        caseDir, sim, depth, ctl, paddleReference, haveState ? &saved : nullptr, fluid.rho0);
    if (restart) { // the neighbour list as the uninterrupted run had it (bit-identical sums)
        NeighbourOrigin origin;
        if (readNeighbourOrigin(startDir, origin)) {
            const std::string misfit = sim.restoreNeighbourOrigin(origin);
            if (!misfit.empty())
                throw InputError(startDir + "/uniform/neighbourOrigin: " + misfit +
                                 ": it was not written with this folder's particles; remove it "
                                 "to restart without it (the run then matches an uninterrupted "
                                 "one to round-off only)");
        } else {
            std::fprintf(stderr,
                         "Warning: %s has no uniform/neighbourOrigin: the neighbour list is "
                         "rebuilt from the positions, so the run matches an uninterrupted one "
                         "to round-off only\n",
                         startDir.c_str());
        }
    }

    FunctionObjectContext ctx{caseDir, t0, s.dx, fluid.rho0, s.scheme.h, s.scheme.kernel};
    ctx.endTime = ctl.endTime;
    ctx.setTankFrom(sim.particles()); // the walls as they stand ('ref' may have moved into sim)
    auto functions = makeFunctionObjects(dicts.controlDict->findDict("functions"), ctx);
    for (auto& f : functions)
        if (const Dictionary* st = haveState ? saved.functionObjectState(f->name()) : nullptr)
            f->restoreState(*st);
    const double minDeltaT = ctl.minDeltaT > 0 ? ctl.minDeltaT
                                               : 1e-3 * ctl.maxCourant * s.scheme.h / fluid.c0;
    if (ctl.adjustTimeStep && ctl.maxDeltaT < minDeltaT) { // (a run of 1e9-fold more steps)
        char what[200];
        std::snprintf(what, sizeof what, "%g s is below minDeltaT %.3g s%s", ctl.maxDeltaT,
                      minDeltaT,
                      ctl.minDeltaT > 0 ? "" : " (its default, 1/1000 of maxCourant h / c0)");
        dicts.controlDict->fail("maxDeltaT", what);
    }

    const std::size_t nFluid = sim.particles().count(ParticleType::Fluid);
    std::size_t nAll = sim.particles().size();
    const double emptyRunAtStart = emptyRunSeconds(); // (a millisecond; the Team line's)
    if (!quiet) {
        std::printf("NamiSPH %s  waveSPH\n", version().c_str());
        // (the lanes: speed differs 2x and results to round-off between vector widths)
        std::printf("Case      : %s\nDate      : %s\nThreads   : %d, pair loops %d doubles a "
                    "block (%s)\n",
                    caseDir.c_str(), nowString().c_str(), omp_get_max_threads(), laneCount,
                    laneInstructionSet);
        std::printf("Particles : %zu (%zu fluid, %zu wall), dx %g m\n", nAll, nFluid,
                    nAll - nFluid, s.dx);
        std::printf("Fluid     : rho0 %g, c0 %g m/s, gamma %g, g (%g %g)\n", fluid.rho0, fluid.c0,
                    fluid.gamma, fluid.g.x, fluid.g.z);
        std::printf("Scheme    : %s\n", s.scheme.describe().c_str());
        char stepping[240];
        if (ctl.adjustTimeStep && sim.diffusionTimeStep() < 1e300)
            std::snprintf(stepping, sizeof stepping,
                          "adjustable step (maxCourant %g, force factor %g, density diffusion "
                          "at most %.3g s, minDeltaT %.3g s)",
                          ctl.maxCourant, s.forceFactor, sim.diffusionTimeStep(), minDeltaT);
        else if (ctl.adjustTimeStep)
            std::snprintf(stepping, sizeof stepping,
                          "adjustable step (maxCourant %g, force factor %g, minDeltaT %.3g s)",
                          ctl.maxCourant, s.forceFactor, minDeltaT);
        else
            std::snprintf(stepping, sizeof stepping, "fixed deltaT %g s", ctl.deltaT);
        if (!wavemakerText.empty()) std::printf("%s", wavemakerText.c_str());
        std::printf("Time      : %g -> %g s, %s, writeInterval %g s\n", t0, ctl.endTime, stepping,
                    ctl.writeInterval);
        if (restart)
            std::printf("Restart   : from %s (step %ld)%s\n", startDir.c_str(), step,
                        haveState ? "" : ", without uniform/time");
        std::printf("Functions :");
        for (const auto& f : functions)
            std::printf(" %s", f->name().c_str());
        std::printf("%s\n\n", functions.empty() ? " none" : "");
        std::fflush(stdout);
    }

    TableFile energy(postProcessingPath(caseDir, "energy", t0, "energy.dat"));
    energy.comment("Energy budget per unit width [J/m] of the fluid: kinetic, potential (m g z), "
                   "internal (Tait equation of state), total");
    energy.comment("time\tstep\tdt\tparticles\tmaxSpeed\tkinetic\tpotential\tinternal\ttotal");

    // A restarted run has already measured at t0: the earlier run's files hold that row.
    std::vector<Schedule> foSchedule;
    for (auto& f : functions) {
        foSchedule.emplace_back(ctl.startTime, f->interval(), t0);
        if (!restart) f->execute(sim, t0);
    }
    Schedule writes(ctl.startTime, ctl.writeInterval, t0), logs(ctl.startTime, ctl.logInterval, t0);
    double t = t0, dt = ctl.deltaT;
    auto logEnergy = [&](double time, double stepDt) {
        const EnergyBudget e = sim.energy();
        energy.row({time, double(step), stepDt, double(sim.particles().count(ParticleType::Fluid)),
                    sim.maxSpeed(), e.kinetic, e.potential, e.internal, e.total()});
    };
    if (!restart) logEnergy(t, 0);
    // Fixed steps: t = anchor + (step - anchorStep) deltaT, anchored as the first run was.
    double anchorTime = t0;
    long anchorStep = step;
    if (!ctl.adjustTimeStep &&
        std::fabs(ctl.startTime + double(step) * ctl.deltaT - t0) < 1e-9 * std::max(1.0, t0))
        anchorTime = ctl.startTime, anchorStep = 0;

    ParticleSnapshot lastGood(sim.particles());
    RestartState lastGoodState = captureState(sim, step, functions);
    double lastWritten = restart ? t0 : -1e300;
    bool lastGoodOnDisk = restart; // then it is the folder the run started from
    auto writeNow = [&] {
        const RestartState st = captureState(sim, step, functions);
        // The state written has passed the checks: it becomes the last good one. Its old
        // copy and the neighbour list are freed while the write's arrays are in memory
        // (the run's memory peak), the list to be rebuilt as it was.
        lastGood = ParticleSnapshot();
        sim.releaseNeighbourList();
        writeTime(caseDir, sim.particles(), st, sim.neighbourOrigin());
        releaseFreeMemory();
        lastGood.capture(sim.particles());
        lastGoodState = st;
        lastGoodOnDisk = true;
        sim.markRestartPoint();
        lastWritten = t;
        const Simulation::Ledger l = sim.ledger();
        if (!quiet)
            std::printf("Write %s/ (ledger: %zu fluid in the domain + %zu overtopped + %zu "
                        "removed otherwise = %zu)\n",
                        timeName(t).c_str(), l.inDomain, l.overtopped, l.removedOther, l.initial);
    };
    const std::string stabilise = "a smaller maxCourant or deltaT, densityDiffusion { delta "
                                  "0.1; } or artificialViscosity in system/sphSchemes";
    auto failUnstable = [&](const std::string& what, const std::string& hint) {
        // The start state is on disk already: never rewrite the case's initial folder.
        const bool atStart = lastGoodState.step == (restart ? info.step : 0);
        // (an empty origin: a restart from there builds its list from the positions; a
        // state already written is left as it is)
        if (!atStart && !lastGoodOnDisk)
            writeTime(caseDir, lastGood.restore(), lastGoodState, NeighbourOrigin{});
        char msg[1400];
        std::snprintf(msg, sizeof msg,
                      "unstable at t = %.6g s (step %ld, dt %.3g s): %s. Last good state "
                      "(t = %.6g s) %s %s/. %s",
                      t, step, dt, what.c_str(), lastGoodState.time,
                      atStart ? "is the start state in" : "written to",
                      (atStart ? startDir.substr(caseDir.size() + 1)
                               : timeName(lastGoodState.time))
                          .c_str(),
                      hint.c_str());
        throw std::runtime_error(msg);
    };

    installStopSignalHandlers();
    ControlDictWatcher watcher(caseDir + "/system/controlDict");
    std::string stopAt = "endTime";
    if (ctl.stopAt != "endTime")
        std::fprintf(stderr,
                     "Warning: system/controlDict has 'stopAt %s;' at the start: ignored (it acts "
                     "when edited in while the run goes on); running to endTime %g s\n",
                     ctl.stopAt.c_str(), ctl.endTime);
    bool stopAfterWrite = false;
    RunSummary r;

    const auto wall0 = std::chrono::steady_clock::now();
    const long steps0 = step;
    bool warnedFixedDt = false, warnedOverWalls = false;
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };

    while (t < ctl.endTime - 1e-12) {
        // Stop requests, before the next step so what is written is a consistent state.
        if ((step - steps0) % 10 == 0 && watcher.poll(stopAt, ctl.endTime)) {
            if (!quiet)
                std::printf("system/controlDict changed: stopAt %s, endTime %g\n", stopAt.c_str(),
                            ctl.endTime);
            if (stopAt == "nextWrite") stopAfterWrite = true;
            if (stopAt == "endTime" && ctl.endTime <= t) break;
        }
        if (const int sig = pendingStopSignal()) {
            std::fprintf(stderr, "Signal %d received: writing t = %g s and stopping\n", sig, t);
            if (lastWritten != t) writeNow();
            r.stopSignal = sig, r.stoppedEarly = true;
            break;
        }
        if (stopAt == "writeNow" || stopAt == "noWriteNow") {
            if (stopAt == "writeNow" && lastWritten != t) writeNow();
            if (!quiet) std::printf("Stopped at t = %g s on request (stopAt %s)\n", t, stopAt.c_str());
            r.stoppedEarly = true;
            break;
        }

        const double stable = sim.stableTimeStep();
        if (ctl.adjustTimeStep) {
            if (stable < minDeltaT)
                failUnstable("the time step collapsed to " + std::to_string(stable) +
                                 " s (minDeltaT " + std::to_string(minDeltaT) +
                                 " s): " + sim.describeMostAccelerated(),
                             "Something is violent there (an impact, particles squeezed "
                             "against a wall): try " + stabilise + "; or lower minDeltaT in "
                             "system/controlDict if such steps are expected.");
            dt = std::min(stable, ctl.maxDeltaT);
            if (step == 0 && ctl.deltaT > 0) dt = std::min(dt, ctl.deltaT);
            // Land exactly on write times and on endTime; an endTime on the write schedule
            // is taken as the schedule's value of it, so a run that ends there stops at the
            // very time an uninterrupted run passes through (and a restart from it matches).
            const double nextWrite = writes.nextTime();
            const double target =
                nextWrite <= ctl.endTime + 1e-9 * std::max(1.0, ctl.endTime) ? nextWrite
                                                                             : ctl.endTime;
            if (t + dt > target - 1e-12)
                dt = target - t;
            else if (t + 1.5 * dt > target)
                dt = 0.5 * (target - t);
        } else {
            dt = std::min(ctl.deltaT, ctl.endTime - t);
            if (!warnedFixedDt && ctl.deltaT > 1.5 * stable) {
                std::fprintf(stderr,
                             "Warning: fixed deltaT %g s exceeds 1.5x the stable step %g s "
                             "(Courant %g, or the density diffusion's limit); the run may "
                             "blow up\n",
                             ctl.deltaT, stable, ctl.maxCourant);
                warnedFixedDt = true;
            }
        }
        sim.step(dt);
        ++step;
        t = ctl.adjustTimeStep ? t + dt : anchorTime + double(step - anchorStep) * ctl.deltaT;
        if (!ctl.adjustTimeStep && t > ctl.endTime) t = ctl.endTime;
        sim.setTime(t); // the loop's time is the reference (no drift from summing dt)

        if (ctl.removeStraySplash) {
            std::vector<std::string> lines;
            std::vector<char> marks = sim.findStraySplash(lines);
            if (!lines.empty()) {
                for (auto& f : functions)
                    f->claimRemoved(sim.particles(), marks);
                std::size_t k = 0; // lines are in index order
                for (std::size_t i = 0; i < marks.size(); ++i)
                    if (marks[i] != Simulation::notRemoved)
                        std::printf("Removed a %s at t = %.9g s: %s\n",
                                    marks[i] == Simulation::overtoppedRemoval
                                        ? "splash particle past the overtopping line (counted as "
                                          "overtopped)"
                                        : "stray splash particle",
                                    t, lines[k++].c_str());
                sim.removeMarked(marks);
            }
            // A few drops are spray the model cannot carry; many are a flow going unstable.
            // Splash thrown over the walls is neither: the walls are lower than the flow
            // throws it (told once, past the same share). (The ledger counts the water
            // afresh: only when something was removed.)
            const Simulation::Ledger l = lines.empty() ? Simulation::Ledger{} : sim.ledger();
            const std::size_t overWalls = lines.empty() ? 0 : sim.removedOverWalls();
            const std::size_t removed = l.removedOther - overWalls;
            const std::size_t allowed = std::max<std::size_t>(10, l.initial / 1000);
            if (removed > allowed)
                failUnstable(std::to_string(removed) + " stray splash particles removed (more than " +
                                 std::to_string(allowed) + ", 0.1 % of the water; removeStraySplash)",
                             "Try " + stabilise + ".");
            if (overWalls > allowed && !warnedOverWalls) {
                std::fprintf(stderr,
                             "Warning: %zu fluid particles thrown over the walls and removed by t = "
                             "%.6g s (more than %zu, 0.1 %% of the water): the walls are lower than "
                             "the flow's splash; raise them (constant/geometryDict, tank max) if "
                             "that water matters\n",
                             overWalls, t, allowed);
                warnedOverWalls = true;
            }
        }
        const Simulation::StateCheck check = sim.checkState();
        if (!check.sound())
            failUnstable(check.message,
                         unsoundStateHint(check.problem, stabilise, ctl.removeStraySplash));
        for (std::size_t k = 0; k < functions.size(); ++k)
            if (foSchedule[k].due(t)) {
                functions[k]->execute(sim, t);
                foSchedule[k].advance(t);
            }
        if (step % 100 == 0) {
            lastGood.capture(sim.particles());
            lastGoodState = captureState(sim, step, functions);
            lastGoodOnDisk = false;
        }
        nAll = sim.particles().size(); // overtopped water may have left
        if (logs.due(t) || t >= ctl.endTime - 1e-12) {
            logs.advance(t);
            logEnergy(t, dt);
            if (!quiet) {
                const double wall = elapsed();
                const double steps = double(step - steps0);
                const double done = (t - t0) / (ctl.endTime - t0);
                const double left = done > 0 ? wall * (1 - done) / done : 0;
                std::printf("Time = %-9.5g / %g s (%5.1f%%)  step %-7ld dt %-8.3g vmax %-7.3g "
                            "| %6.0f steps/s %8.3g particle-steps/s  elapsed %s  left %s\n",
                            t, ctl.endTime, 100 * done, step, dt, sim.maxSpeed(),
                            wall > 0 ? steps / wall : 0, wall > 0 ? steps * double(nAll) / wall : 0,
                            clockString(wall).c_str(), clockString(left).c_str());
                if (verbose) {
                    const EnergyBudget e = sim.energy();
                    std::printf("    energy: kinetic %.6g potential %.6g internal %.6g total "
                                "%.6g J/m; %s\n",
                                e.kinetic, e.potential, e.internal, e.total(),
                                sim.describeMostAccelerated().c_str());
                }
                std::fflush(stdout);
            }
        }
        const Simulation::Ledger ledger = sim.ledger();
        if (!ledger.balanced()) {
            char msg[256];
            std::snprintf(
                msg, sizeof msg,
                "particle ledger broken at t = %.6g s: %zu fluid in the domain + %zu overtopped + "
                "%zu removed otherwise != %zu at the start",
                t, ledger.inDomain, ledger.overtopped, ledger.removedOther, ledger.initial);
            throw std::runtime_error(msg);
        }
        if (writes.due(t) || t >= ctl.endTime - 1e-12) {
            writes.advance(t);
            writeNow();
            if (stopAfterWrite) {
                if (!quiet) std::printf("Stopped at t = %g s on request (stopAt nextWrite)\n", t);
                r.stoppedEarly = true;
                break;
            }
        }
    }
    if (!r.stoppedEarly && lastWritten != t) writeNow(); // endTime lowered below the last write
    for (auto& f : functions)
        f->finish(t);
    const Simulation::Ledger ledger = sim.ledger();
    std::printf("Ledger: %zu fluid particles at the start = %zu in the domain + %zu overtopped + "
                "%zu removed otherwise\n",
                ledger.initial, ledger.inDomain, ledger.overtopped, ledger.removedOther);
    if (const VolumeCompensation* c = sim.volumeCompensation())
        std::printf("Volume compensation: %.6g m3/m removed; the paddle has drifted %.6g m forward "
                    "to make it good (target %.6g m)\n",
                    c->volume(), c->displacement(t), c->target());
    if (ctl.removeStraySplash)
        std::printf("Stray splash: %zu fluid particles removed (density out of 0.7-1.3 rho0 with "
                    "a fluid kernel sum below %g, or thrown over the walls: %zu of them; "
                    "removeStraySplash)\n",
                    ledger.removedOther, Simulation::strayFluidSupport, sim.removedOverWalls());
    if (sim.settings().scheme.contactRadius > 0)
        std::printf("Wall contact: %ld fluid particle-evaluations pushed off a wall particle "
                    "closer than %g dx\n",
                    sim.wallContacts(), sim.settings().scheme.contactRadius);
    r.steps = step - steps0;
    r.endTime = t;
    r.wallSeconds = elapsed();
    r.particles = nAll;
    r.fluidParticles = nFluid;
    std::printf(
        "\nEnd: %ld steps, %.2f s wall, %.3g particle-steps/s, %.3g ms/step, %zu particles\n",
        r.steps, r.wallSeconds, r.steps * double(nAll) / std::max(r.wallSeconds, 1e-9),
        1e3 * r.wallSeconds / std::max<long>(r.steps, 1), nAll);
    if (omp_get_max_threads() > 1)
        std::printf("Team: %d threads, an empty run of the team %.2f us at the start, %.2f us at "
                    "the end (the hand-over between the cores, which their distance sets)\n",
                    omp_get_max_threads(), 1e6 * emptyRunAtStart, 1e6 * emptyRunSeconds());
    std::fflush(stdout);
    return r;
}

} // namespace nami
