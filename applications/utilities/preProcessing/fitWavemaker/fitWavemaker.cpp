// fitWavemaker: writes the piston motion (the case's timeSeries paddle file) that makes a
// target elevation record at a gauge, and corrects it from a run's computed record:
//   fitWavemaker -target record.dat            first guess, linear theory
//   waveSPH; fitWavemaker -target record.dat -correct      ... repeat
// Each -correct (and -compare) prints how well the last run followed the target and
// appends it to postProcessing/fitWavemaker/iterations.dat; -correct leaves the file as it
// is, and says "converged", once the run meets the targets (-rmsTarget, -heightTarget).
#include "nami/boundaries/WavemakerFit.hpp"
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/AtomicFile.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableReader.hpp"
#include "nami/measurement/SurfaceGauges.hpp"
#include "nami/physics/PistonSpectrum.hpp"
#include "nami/solver/CaseSettings.hpp"
#include "nami/solver/FunctionObject.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

nami::Table readTableFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw nami::InputError("fitWavemaker: cannot open '" + path + "'");
    return nami::readTable(in, path, nami::FirstColumn::Time);
}

// Column 'name' of the table, or its second column when the table names none such.
nami::TimeRecord recordColumn(const nami::Table& t, const std::string& name,
                              const std::string& path, bool required) {
    if (t.columns.size() < 2 || t.rows() < 16)
        throw nami::InputError(path + ": expected a time column and an elevation column, 16 "
                                      "rows or more");
    std::size_t c = 0;
    for (std::size_t k = 1; k < t.names.size(); ++k)
        if (t.names[k] == name) c = k;
    if (!c) {
        if (required) throw nami::InputError(path + ": has no column '" + name + "'");
        c = 1;
    }
    return {t.columns[0], t.columns[c]};
}

// The computed record: postProcessing/<gauges>/<start>/surfaceElevation.dat, restart
// folders joined in time order.
nami::TimeRecord computedRecord(const std::string& dir, const std::string& fo,
                                const std::string& gauge) {
    const fs::path base = fs::path(dir) / "postProcessing" / fo;
    std::vector<std::pair<double, fs::path>> parts;
    if (fs::is_directory(base))
        for (const auto& e : fs::directory_iterator(base)) {
            const fs::path f = e.path() / "surfaceElevation.dat";
            if (fs::exists(f)) parts.push_back({std::atof(e.path().filename().c_str()), f});
        }
    if (parts.empty())
        throw nami::InputError("fitWavemaker: no " + base.string() +
                               "/<time>/surfaceElevation.dat: run waveSPH first");
    std::sort(parts.begin(), parts.end());
    nami::TimeRecord r;
    for (const auto& [start, f] : parts) {
        const nami::TimeRecord p = recordColumn(readTableFile(f.string()), gauge, f.string(), true);
        for (std::size_t i = 0; i < p.t.size(); ++i)
            if (r.t.empty() || p.t[i] > r.t.back()) r.t.push_back(p.t[i]), r.y.push_back(p.y[i]);
    }
    return r;
}

void writePaddleFile(const std::string& path, const nami::PaddleSignal& p,
                     const std::string& about) {
    std::ostringstream os;
    os << "# Piston wavemaker motion written by fitWavemaker: " << about << "\n"
       << "# t [s], X displacement [m], eta at the paddle face by linear theory [m]\n"
       << "# time\tX\teta\n";
    char buf[96];
    for (std::size_t i = 0; i < p.t.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.10g\t%.10g\t%.10g\n", p.t[i], p.X[i], p.etaPaddle[i]);
        os << buf;
    }
    nami::writeTextAtomically(path, os.str());
}

} // namespace

int main(int argc, char** argv) {
    return nami::runGuarded("fitWavemaker", [&] {
        nami::CommandLine cl("fitWavemaker",
                             "Piston motion that reproduces a target elevation record at a "
                             "gauge: a first guess by linear theory, or (-correct) the "
                             "correction of the last run's. Writes the case's timeSeries "
                             "paddle file; a report table on stdout.");
        cl.options().add_options()("target", po::value<std::string>(),
                                   "the target record: a table 'time eta' (or with named columns)")(
            "gauge", po::value<std::string>()->default_value("G1"),
            "the gauge (of the 'gauges' function object) the record belongs to")(
            "column", po::value<std::string>(),
            "the target file's column (default: the gauge's "
            "name if it has one, else the second)")("x", po::value<double>(),
                                                    "gauge position [m] instead of the gauge's")(
            "fLow", po::value<double>(), "lowest frequency generated [Hz] (default 0.5 f_peak)")(
            "fHigh", po::value<double>(), "highest frequency generated [Hz] (default 2 f_peak)")(
            "taper", po::value<double>(),
            "taper at both ends of the record [s] (default 2 / f_peak)")(
            "relax", po::value<double>()->default_value(1.0),
            "fraction of the linear correction applied (0 < relax <= 1)")(
            "from", po::value<double>(), "comparison window start [s] (default: after the taper)")(
            "to", po::value<double>(), "comparison window end [s] (default: before the end taper)")(
            "correct", "correct the paddle file from the last run's gauge record, unless that "
                       "record already meets the targets")(
            "rmsTarget", po::value<double>()->default_value(0.05, "0.05"),
            "converged when RMS(error) / std(target) is below this")(
            "heightTarget", po::value<double>()->default_value(0.02),
            "... and the mean wave height is within this fraction")(
            "compare", "only report how well the last run followed the target");
        // (a band from 0 Hz would ask the piston for the record's mean: an unbounded stroke)
        cl.positive({"fLow", "fHigh", "rmsTarget", "heightTarget"});
        cl.nonNegative({"taper"});
        if (!cl.parse(argc, argv)) return 0;
        const std::string dir = cl.caseDir();
        if (!cl.has("target"))
            throw nami::InputError("fitWavemaker: give the target record: -target FILE");
        const std::string targetPath = cl.get<std::string>("target");
        const std::string gauge = cl.get<std::string>("gauge");
        const nami::TimeRecord target = nami::uniformRecord(recordColumn(
            readTableFile(targetPath), cl.has("column") ? cl.get<std::string>("column") : gauge,
            targetPath, cl.has("column")));
        if (target.t.front() < 0) throw nami::InputError(targetPath + ": times before 0");

        // The paddle file the case runs.
        const std::string wpPath = dir + "/constant/waveProperties";
        auto wp = nami::readDictionary(wpPath, "constant/waveProperties");
        const nami::Dictionary* wm = wp->findDict("wavemaker");
        if (!wm) wp->failMissing("wavemaker", "a sub-dictionary { type timeSeries; file ...; }");
        if (wm->get<std::string>("type") != "timeSeries")
            wm->fail("type", "must be timeSeries for fitWavemaker (its 'file' is what it writes)");
        const std::string file = wm->get<std::string>("file");
        const std::string paddlePath =
            file.size() && file[0] == '/' ? file : dir + "/constant/" + file;

        // Flume: depth and paddle face from the initial particles, gauge x from controlDict.
        const nami::MeasurementContext ctx = nami::readMeasurementContext(dir);
        const auto times = nami::listTimeDirectories(dir, "particles.vtu");
        const nami::Particles pa =
            nami::readParticlesVtu(dir + "/" + times.front().name + "/particles.vtu");
        double face = -1e300;
        for (std::size_t i = 0; i < pa.size(); ++i)
            if (pa.type[i] == int(nami::ParticleType::Paddle)) face = std::max(face, pa.x[i]);
        if (face < -1e299) throw nami::InputError(dir + ": the case has no paddle particles");
        face += 0.5 * ctx.dx;
        std::string foName;
        double gx = 0;
        auto control = nami::readDictionary(dir + "/system/controlDict", "system/controlDict");
        const nami::Dictionary* fo = nami::findFunctionObject(*control, "gauges", "", &foName);
        if (cl.has("x")) {
            gx = cl.get<double>("x");
        } else {
            if (!fo)
                throw nami::InputError("fitWavemaker: system/controlDict has no 'gauges' function "
                                       "object (or give -x)");
            bool found = false;
            for (const nami::Gauge& g :
                 nami::readGaugeSettings(*fo, ctx.dx, {"type", "interval"}).gauges)
                if (g.name == gauge) gx = g.x, found = true;
            if (!found) fo->fail("gauges", "has no gauge '" + gauge + "' (fitWavemaker -gauge)");
        }
        nami::WavemakerFitSettings s;
        s.depth = wm->getPositiveOrDefault("depth", nami::waterDepth(pa, ctx.dx));
        s.distance = gx - face;
        if (s.distance < 0)
            throw nami::InputError("fitWavemaker: the gauge is behind the paddle face");
        const double dt = (target.t.back() - target.t.front()) / double(target.t.size() - 1);
        const double fp = nami::peakFrequency(target.y, dt);
        s.band.low = cl.has("fLow") ? cl.get<double>("fLow") : 0.5 * fp;
        s.band.high = cl.has("fHigh") ? cl.get<double>("fHigh") : 2 * fp;
        if (s.band.low >= s.band.high)
            throw nami::InputError("fitWavemaker: -fLow must be below -fHigh");
        s.taper = cl.has("taper") ? cl.get<double>("taper") : 2 / fp;
        s.relaxation = cl.get<double>("relax");
        if (s.relaxation <= 0 || s.relaxation > 1)
            throw nami::InputError("fitWavemaker: -relax must be in (0, 1]");
        const double from = cl.has("from") ? cl.get<double>("from") : target.t.front() + s.taper;
        const double to = cl.has("to") ? cl.get<double>("to") : target.t.back() - s.taper;
        if (from >= to)
            throw nami::InputError(
                "fitWavemaker: the comparison window is empty (-from, -to, -taper)");

        char about[320];
        std::snprintf(
            about, sizeof about,
            "target %s at x = %g m (%g m from the paddle face), depth %g m, peak %.4g Hz, "
            "band %.4g-%.4g Hz, taper %g s",
            targetPath.c_str(), gx, s.distance, s.depth, fp, s.band.low, s.band.high, s.taper);
        std::printf("# fitWavemaker: %s\n", about);
        if (!cl.has("correct") && !cl.has("compare")) {
            writePaddleFile(paddlePath, nami::firstGuessPaddle(target, s),
                            std::string(about) + ", first guess");
            std::printf("# first guess (linear piston theory) written to %s\n", paddlePath.c_str());
            fs::remove(dir + "/postProcessing/fitWavemaker/iterations.dat");
            return 0;
        }
        const nami::TimeRecord computed =
            computedRecord(dir, foName.empty() ? "gauges" : foName, gauge);
        // A run shorter than the record is compared (and corrects) over its own stretch.
        const double runTo = std::min(to, computed.t.back() - s.taper);
        if (runTo <= from)
            throw nami::InputError("fitWavemaker: the run's record ends at " +
                                   std::to_string(computed.t.back()) +
                                   " s, before the comparison window");
        const nami::RecordMismatch m = nami::compareRecords(target, computed, from, runTo);
        const fs::path logPath = fs::path(dir) / "postProcessing/fitWavemaker/iterations.dat";
        int iteration = 1;
        if (fs::exists(logPath)) {
            std::ifstream in(logPath);
            std::string line;
            while (std::getline(in, line))
                iteration += !line.empty() && line[0] != '#';
        }
        char row[200];
        std::snprintf(row, sizeof row, "%d\t%.5f\t%.5f\t%.5f\t%+.5f\n", iteration, m.rmsOverStd,
                      m.targetMeanHeight, m.computedMeanHeight, m.heightError());
        std::printf("# the run's record at %s against the target, %g <= t <= %g s\n", gauge.c_str(),
                    from, runTo);
        std::printf("# iteration\trmsOverStd\tHmeanTarget\tHmeanComputed\theightError\n%s", row);
        fs::create_directories(logPath.parent_path());
        const bool fresh = !fs::exists(logPath);
        std::ofstream log(logPath, std::ios::app);
        if (fresh)
            log << "# fitWavemaker iterations: " << about << "\n"
                << "# iteration\trmsOverStd\tHmeanTarget\tHmeanComputed\theightError\n";
        log << row;
        const bool converged = m.rmsOverStd < cl.get<double>("rmsTarget") &&
                               std::abs(m.heightError()) < cl.get<double>("heightTarget");
        std::printf("# %s (targets: RMS/std < %g, |height error| < %g)\n",
                    converged ? "converged" : "not converged", cl.get<double>("rmsTarget"),
                    cl.get<double>("heightTarget"));
        if (cl.has("compare")) return 0;
        if (converged) {
            std::printf("# %s kept: it made this record\n", paddlePath.c_str());
            return 0;
        }

        const nami::Table current = readTableFile(paddlePath);
        if (current.columns.size() < 2)
            throw nami::InputError(paddlePath + ": expected columns 't X [eta]'");
        nami::PaddleSignal p;
        p.t = current.columns[0], p.X = current.columns[1];
        writePaddleFile(paddlePath, nami::correctedPaddle(p, target, computed, s),
                        std::string(about) + ", corrected " + std::to_string(iteration) +
                            " time(s)");
        std::printf("# corrected motion written to %s\n", paddlePath.c_str());
        return 0;
    });
}
