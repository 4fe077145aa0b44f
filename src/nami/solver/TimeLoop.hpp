#pragma once
// TimeLoop: runs a case from its start time (or, with startFrom latestTime, from the newest
// complete time folder) to endTime: time steps, writes of time folders (particles.vtu and
// the restart state uniform/time) and the ParaView index, function objects, the energy
// budget (postProcessing/energy/<startTime>/energy.dat) and progress lines on stdout.
// A state that goes bad stops the run with a message and the last good state written; a
// stop request (SIGINT, SIGTERM, stopAt writeNow) ends it after a complete write.
#include <string>

namespace nami {

enum class Verbosity { Quiet, Normal, Verbose };

struct RunOptions {
    Verbosity verbosity = Verbosity::Normal;
};

struct RunSummary {
    long steps = 0;
    double endTime = 0, wallSeconds = 0;
    std::size_t particles = 0, fluidParticles = 0;
    int stopSignal = 0;      // SIGINT/SIGTERM that ended the run early, 0 if none
    bool stoppedEarly = false; // by a signal or a stopAt edit
};

// Throws InputError for bad input and std::runtime_error ("unstable ...") on blow-up.
RunSummary runCase(const std::string& caseDir, const RunOptions& options = {});

} // namespace nami
