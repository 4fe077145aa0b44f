// waveStats: zero-crossing wave statistics of every column of a time-series table
// (file or stdin), e.g.   sampleGauges -case . | waveStats -from 20 -to 60
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/io/TableReader.hpp"
#include "nami/measurement/WaveStatistics.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("waveStats", [&] {
        nami::CommandLine cl(
            "waveStats",
            "Zero-crossing statistics (Goda) of each column of a table whose first "
            "column is time; reads FILE or stdin.",
            false);
        cl.options().add_options()("file", po::value<std::string>(),
                                   "input table (default, or -: stdin)")(
            "from", po::value<double>()->default_value(-1e300, "record start"),
            "start of the analysis window [s]")(
            "to", po::value<double>()->default_value(1e300, "record end"),
            "end of the analysis window [s]")("down",
                                              "zero-down-crossing instead of zero-up-crossing");
        cl.positional("file", 1);
        if (!cl.parse(argc, argv)) return 0;
        nami::Table table;
        std::string source = "stdin";
        if (cl.has("file") && cl.get<std::string>("file") != "-") {
            source = cl.get<std::string>("file");
            std::ifstream in(source);
            if (!in) throw nami::InputError("waveStats: cannot open '" + source + "'");
            table = nami::readTable(in, source, nami::FirstColumn::Time);
        } else {
            table = nami::readTable(std::cin, source, nami::FirstColumn::Time);
        }
        if (table.columns.size() < 2 || table.rows() < 2)
            throw nami::InputError(
                "waveStats: the input holds no time series (need a time column and "
                "at least one value column)");
        const double from = cl.get<double>("from"), to = cl.get<double>("to");
        // A window that holds no stretch of the record is an input error, not a table of 0s.
        auto seconds = [](double t) {
            char s[32];
            std::snprintf(s, sizeof s, "%g s", t);
            return std::string(s);
        };
        if (!(to > from))
            throw nami::InputError("waveStats: -to " + seconds(to) + " is not after -from " +
                                   seconds(from));
        const std::vector<double>& time = table.columns[0];
        std::string window; // (the table's header says it too)
        if (from > -1e300) window = "t >= " + seconds(from);
        if (to < 1e300) window += (window.empty() ? "t <= " : ", t <= ") + seconds(to);
        if (std::count_if(time.begin(), time.end(),
                          [&](double t) { return t >= from && t <= to; }) < 2)
            throw nami::InputError("waveStats: " + source + " holds fewer than two samples in " +
                                   window + " (its times run " + seconds(time.front()) + " to " +
                                   seconds(time.back()) + ")");
        const bool down = cl.has("down");
        std::printf("# waveStats: zero-%s-crossing analysis%s%s", down ? "down" : "up",
                    window.empty() ? "" : ", ", window.c_str());
        std::printf("\n# column\twaves\tHmean\tH1/3\tHmax\tTmean\tmeanLevel\n");
        for (std::size_t c = 1; c < table.columns.size(); ++c) {
            const nami::WaveStatistics s =
                nami::zeroCrossingStatistics(table.columns[0], table.columns[c], from, to, down);
            std::printf("%s\t%d\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", table.names[c].c_str(), s.waves,
                        s.meanHeight, s.significantHeight, s.maxHeight, s.meanPeriod, s.meanLevel);
        }
        return 0;
    });
}
