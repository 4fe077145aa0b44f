// reflectionAnalysis: incident and reflected waves from a pair of gauges (Goda & Suzuki
// 1976) in a gauges table (file or stdin), e.g.
//   reflectionAnalysis -pair P1 P2 -depth 0.3 -from 20 -to 40 surfaceElevation.dat
// Gauge positions come from the table's '# gauge NAME x X' lines (as the 'gauges'
// function object and sampleGauges write them), or -spacing.
#include "nami/measurement/ReflectionAnalysis.hpp"
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/io/TableReader.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("reflectionAnalysis", [&] {
        nami::CommandLine cl("reflectionAnalysis",
                             "Incident and reflected wave heights and the reflection "
                             "coefficient from two gauges of a table (Goda & Suzuki 1976); "
                             "reads FILE or stdin.",
                             false);
        cl.options().add_options()("file", po::value<std::string>(),
                                   "gauges table (default, or -: stdin)")(
            "pair", po::value<std::vector<std::string>>()->multitoken(),
            "the two gauges, the first nearer the wavemaker")("depth", po::value<double>(),
                                                              "still-water depth at the pair [m]")(
            "spacing", po::value<double>(),
            "gauge spacing [m] (default: from the table's comments)")(
            "from", po::value<double>()->default_value(-1e300, "record start"),
            "start of the window [s]")(
            "to", po::value<double>()->default_value(1e300, "record end"), "end of the window [s]")(
            "fLow", po::value<double>()->default_value(0.0), "lowest frequency used [Hz]")(
            "fHigh", po::value<double>()->default_value(1e300, "no limit"),
            "highest frequency used [Hz]");
        cl.positional("file", 1);
        cl.positive({"depth", "spacing", "fHigh"});
        cl.nonNegative({"fLow"});
        if (!cl.parse(argc, argv)) return 0;
        if (!cl.has("pair") || cl.get<std::vector<std::string>>("pair").size() != 2)
            throw nami::InputError("reflectionAnalysis: give two gauges: -pair G1 G2");
        if (!cl.has("depth"))
            throw nami::InputError("reflectionAnalysis: give the depth at the pair: -depth H");
        const auto pair = cl.get<std::vector<std::string>>("pair");
        std::string text, source = "stdin";
        if (cl.has("file") && cl.get<std::string>("file") != "-") {
            source = cl.get<std::string>("file");
            std::ifstream in(source);
            if (!in) throw nami::InputError("reflectionAnalysis: cannot open '" + source + "'");
            text.assign(std::istreambuf_iterator<char>(in), {});
        } else {
            text.assign(std::istreambuf_iterator<char>(std::cin), {});
        }
        std::map<std::string, double> position; // from "# gauge NAME x X ..." lines
        {
            std::istringstream lines(text);
            std::string line;
            while (std::getline(lines, line)) {
                std::istringstream w(line);
                std::string hash, word, name, xw;
                double x;
                if (w >> hash >> word >> name >> xw >> x && hash == "#" && word == "gauge" &&
                    xw == "x")
                    position[name] = x;
            }
        }
        std::istringstream in(text);
        const nami::Table t = nami::readTable(in, source, nami::FirstColumn::Time);
        std::size_t col[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            for (std::size_t c = 1; c < t.names.size(); ++c)
                if (t.names[c] == pair[k]) col[k] = c;
            if (!col[k]) throw nami::InputError(source + ": has no column '" + pair[k] + "'");
        }
        double spacing = 0;
        if (cl.has("spacing")) {
            spacing = cl.get<double>("spacing");
        } else {
            if (!position.count(pair[0]) || !position.count(pair[1]))
                throw nami::InputError(source + ": no '# gauge NAME x X' lines for " + pair[0] +
                                       " and " + pair[1] + ": give -spacing");
            spacing = position[pair[1]] - position[pair[0]];
        }
        if (spacing <= 0)
            throw nami::InputError("reflectionAnalysis: the second gauge must be farther from the "
                                   "wavemaker (spacing > 0)");
        const double from = cl.get<double>("from"), to = cl.get<double>("to");
        nami::ReflectionResult r;
        try {
            r = nami::separateIncidentReflected(t.columns[0], t.columns[col[0]], t.columns[col[1]],
                                                spacing, cl.get<double>("depth"), from, to,
                                                cl.get<double>("fLow"), cl.get<double>("fHigh"));
        } catch (const std::invalid_argument& e) {
            throw nami::InputError(source + ": " + e.what());
        }
        std::printf("# reflectionAnalysis (Goda & Suzuki 1976): %s-%s, spacing %g m, depth %g m",
                    pair[0].c_str(), pair[1].c_str(), spacing, cl.get<double>("depth"));
        if (from > -1e300) std::printf(", t >= %g%s", from, to < 1e300 ? "" : " s");
        if (to < 1e300) std::printf(", t <= %g s", to);
        std::printf("\n# %d components, %.4g-%.4g Hz (0.05 < spacing/L < 0.45)\n", r.components,
                    r.fLow, r.fHigh);
        std::printf(
            "# Hincident: toward the far end; Hreflected: toward the wavemaker (4 sqrt(m0))\n");
        std::printf("# Hincident\tHreflected\tKr\n%.6g\t%.6g\t%.6g\n", r.incidentHeight,
                    r.reflectedHeight, r.coefficient);
        return 0;
    });
}
