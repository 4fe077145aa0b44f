// waveSPH: the weakly-compressible SPH solver of NamiSPH. Reads the case (system/,
// constant/, 0/particles.vtu), runs to endTime, writes time folders, the ParaView index
// and postProcessing/ tables. SIGINT/SIGTERM end the run after a complete write (exit
// 128 + signal); 'stopAt writeNow;' edited into the controlDict does so with exit 0.
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/core/MemoryPolicy.hpp"
#include "nami/solver/TimeLoop.hpp"

int main(int argc, char** argv) {
    nami::useSystemMemoryForLargeArrays();
    return nami::runGuarded("waveSPH", [&] {
        nami::CommandLine cl("waveSPH",
                             "Weakly-compressible SPH wave flume solver (2-D, x-z plane).");
        cl.options().add_options()("quiet", "only warnings, errors and the final summary")(
            "verbose", "also the energy budget and the most accelerated particle at each log");
        if (!cl.parse(argc, argv)) return 0;
        if (cl.has("quiet") && cl.has("verbose"))
            throw nami::InputError("waveSPH: -quiet and -verbose exclude each other");
        nami::RunOptions options;
        if (cl.has("quiet")) options.verbosity = nami::Verbosity::Quiet;
        if (cl.has("verbose")) options.verbosity = nami::Verbosity::Verbose;
        const nami::RunSummary r = nami::runCase(cl.caseDir(), options);
        return r.stopSignal ? 128 + r.stopSignal : 0;
    });
}
