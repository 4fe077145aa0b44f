// damBreakErrors: compares a dam-break run's front and column height
// (postProcessing/<name>/<startTime>/front.dat) with Martin & Moyce (1952) and
// Koshizuka & Oka (1996), unshifted and with the best time shift |dT| <= 0.5.
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/measurement/DamBreakComparison.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("damBreakErrors", [&] {
        nami::CommandLine cl(
            "damBreakErrors",
            "Errors of a dam-break run against Martin & Moyce (1952) and Koshizuka & "
            "Oka (1996): a table on stdout, RMS lines in '#' comments.");
        cl.options().add_options()("width", po::value<double>()->required(), "column width a [m]")(
            "name", po::value<std::string>()->default_value("front"), "function object name")(
            "data", po::value<std::string>(), "validation data folder (default etc/validation)")(
            "table", po::value<std::string>(),
            "a front table 'time front height' [s, m, m] to compare instead of the case's "
            "(another code's results, measured as damBreakFront does)");
        if (!cl.parse(argc, argv)) return 0;
        const std::string dir = cl.caseDir();
        const double a = cl.get<double>("width");
        if (!(a > 0)) throw nami::InputError("damBreakErrors: -width must be > 0");
        const std::string name = cl.get<std::string>("name");
        std::string table;
        if (cl.has("table")) {
            table = cl.get<std::string>("table");
            if (!std::filesystem::exists(table))
                throw nami::InputError("damBreakErrors: -table '" + table + "': file not found");
        } else {
            auto starts = nami::listTimeDirectories(dir + "/postProcessing/" + name, "front.dat");
            if (starts.empty())
                throw nami::InputError(dir + "/postProcessing/" + name +
                                       "/<startTime>/front.dat: not found (did waveSPH run with "
                                       "a damBreakFront function object named '" +
                                       name + "'?)");
            table = dir + "/postProcessing/" + name + "/" + starts.front().name + "/front.dat";
        }
        const std::string data =
            cl.has("data") ? cl.get<std::string>("data") : nami::validationDataDir();

        const nami::Series front = nami::readTableColumns(table, 0, 1);
        const nami::Series height = nami::readTableColumns(table, 0, 2);
        const double g = 9.81;
        // Martin & Moyce front: T = t sqrt(2g/a), Z = x/a; height: tau = t sqrt(g/a), H = h/(2a).
        nami::Series zFront, hCol;
        for (std::size_t k = 0; k < front.t.size(); ++k) {
            zFront.t.push_back(front.t[k] * std::sqrt(2 * g / a));
            zFront.y.push_back(front.y[k] / a);
            hCol.t.push_back(height.t[k] * std::sqrt(g / a));
            hCol.y.push_back(height.y[k] / (2 * a));
        }
        struct Case {
            const char* label;
            const char* file;
            const nami::Series* sim;
            double Tmin, Tmax;
        };
        const Case cases[] = {
            {"MartinMoyce1952_front", "dambreak_martin_moyce_1952_n2_front.csv", &zFront, 0.84,
             3.33},
            {"MartinMoyce1952_height", "dambreak_martin_moyce_1952_n2_height.csv", &hCol, 0.5, 10},
            {"KoshizukaOka1996_front", "dambreak_koshizuka_oka_1996_front.csv", &zFront, 0.38, 3.1},
        };
        std::printf("# damBreakErrors: case %s, column width a = %g m, data %s\n", dir.c_str(), a,
                    data.c_str());
        std::printf("# dataset\tT\texperiment\tsimulated\trelativeError\n");
        std::vector<std::pair<std::string, nami::Comparison>> results;
        for (const Case& c : cases) {
            const nami::Series exp = nami::readValidationCsv(data + "/" + c.file);
            const nami::Comparison cmp = nami::compareSeries(*c.sim, exp, c.Tmin, c.Tmax, 0.5);
            for (const auto& r : cmp.rows)
                std::printf("%s\t%.4g\t%.4g\t%.4g\t%+.4f\n", c.label, r.T, r.experiment,
                            r.simulated, r.relativeError);
            results.emplace_back(c.label, cmp);
        }
        for (const auto& [label, cmp] : results)
            std::printf("# RMS %s: unshifted %.2f %%, best shift dT = %+.3f: %.2f %%\n",
                        label.c_str(), 100 * cmp.rmsUnshifted, cmp.bestShift, 100 * cmp.rmsShifted);
        return 0;
    });
}
