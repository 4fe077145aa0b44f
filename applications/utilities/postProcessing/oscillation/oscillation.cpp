// oscillation: period, amplitude decay and effective numerical viscosity of one column
// of a time-series table (e.g. a gauge of a standing wave); with -length and -depth it
// also gives the linear standing-wave period of that tank mode and the error against it.
#include "nami/measurement/Oscillation.hpp"
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/measurement/DamBreakComparison.hpp"

#include <cmath>
#include <cstdio>
#include <numeric>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("oscillation", [&] {
        nami::CommandLine cl("oscillation",
                             "Period and amplitude decay of column N of a '#'-commented table.",
                             false);
        cl.options().add_options()("file", po::value<std::string>()->required(), "table file")(
            "column", po::value<int>()->default_value(1), "value column (0 is time)")(
            "from", po::value<double>()->default_value(-1e300, "record start"), "start time")(
            "label", po::value<std::string>()->default_value(""), "label for the output line")(
            "length", po::value<double>(), "tank length l [m] (standing wave)")(
            "depth", po::value<double>(), "water depth d [m] (standing wave)")(
            "mode", po::value<int>()->default_value(1), "standing-wave mode n");
        cl.positive({"length", "depth", "mode"});
        if (!cl.parse(argc, argv)) return 0;
        if (cl.has("length") != cl.has("depth"))
            throw nami::InputError("oscillation: linear theory's period needs both -length and "
                                   "-depth (see oscillation -help)");
        const int col = cl.get<int>("column");
        if (col < 1) throw nami::InputError("oscillation: -column must be >= 1");
        nami::Series s = nami::readTableColumns(cl.get<std::string>("file"), 0, col);
        nami::Series w;
        for (std::size_t k = 0; k < s.t.size(); ++k)
            if (s.t[k] >= cl.get<double>("from")) w.t.push_back(s.t[k]), w.y.push_back(s.y[k]);
        if (w.t.size() < 4)
            throw nami::InputError(cl.get<std::string>("file") + ": too few rows to analyse");
        const double mean = std::accumulate(w.y.begin(), w.y.end(), 0.0) / double(w.y.size());
        const nami::OscillationAnalysis a = nami::analyseOscillation(w.t, w.y, mean);
        if (a.upCrossings.size() < 2) // (it printed a period of 0 s and no loss)
            throw nami::InputError(cl.get<std::string>("file") + ": column " + std::to_string(col) +
                                   " crosses its mean upwards " +
                                   std::to_string(a.upCrossings.size()) +
                                   " time(s) in the window: no period to measure (needs 2)");
        std::printf("# %s period %.5g s, %zu up-crossings, amplitude loss %.4g %% per period, "
                    "decay rate %.4g 1/s",
                    cl.get<std::string>("label").c_str(), a.period, a.upCrossings.size(),
                    100 * a.amplitudeLossPerPeriod, a.decayRate);
        if (cl.has("length") && cl.has("depth")) {
            const double k = cl.get<int>("mode") * M_PI / cl.get<double>("length");
            const double T =
                2 * M_PI / std::sqrt(9.81 * k * std::tanh(k * cl.get<double>("depth")));
            std::printf(", linear T %.5g s (error %+.3g %%), nu_num %.3g m^2/s", T,
                        100 * (a.period / T - 1), nami::numericalViscosity(a.decayRate, k));
        }
        std::printf("\n# peakTime\tamplitude\n");
        for (std::size_t k = 0; k < a.peakTimes.size(); ++k)
            std::printf("%.6g\t%.6g\n", a.peakTimes[k], a.peakAmplitudes[k]);
        return 0;
    });
}
