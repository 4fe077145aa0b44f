// sampleGauges: surface elevation at the gauges of a case from its saved time folders,
// with the same code as the in-run 'gauges' function object: a table on stdout, or with
// -write the in-run file layout under postProcessing/<name>Sampled/<firstTime>/.
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/core/TerminalProgress.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/AtomicFile.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableFile.hpp"
#include "nami/measurement/GaugeTable.hpp"
#include "nami/measurement/SurfaceGauges.hpp"
#include "nami/solver/CaseSettings.hpp"
#include "nami/solver/FunctionObject.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("sampleGauges", [&] {
        nami::CommandLine cl(
            "sampleGauges",
            "Surface elevation at gauges from saved time folders (same method as the "
            "solver's 'gauges' function object).");
        cl.options().add_options()(
            "dict", po::value<std::string>(),
            "gauge dictionary file (default: the 'gauges' function object in "
            "system/controlDict)")("name", po::value<std::string>(),
                                   "which gauges function object (default: the first)")(
            "time", po::value<std::string>()->default_value("all"),
            "times: A:B, A:, :B, A, latestTime, all")(
            "write", "write postProcessing/<name>Sampled/<firstTime>/surfaceElevation.dat instead "
                     "of stdout");
        if (!cl.parse(argc, argv)) return 0;
        const std::string dir = cl.caseDir();
        const nami::MeasurementContext ctx = nami::readMeasurementContext(dir);

        std::unique_ptr<nami::Dictionary> file;
        const nami::Dictionary* gaugeDict = nullptr; // (its file and lines name what is wrong)
        std::string name = cl.has("name") ? cl.get<std::string>("name") : "";
        if (cl.has("dict")) {
            const std::string f = cl.get<std::string>("dict");
            if (!std::filesystem::exists(f))
                throw nami::InputError("sampleGauges: -dict file '" + f + "' not found");
            file = nami::readDictionary(f, f);
            gaugeDict = file.get();
            if (name.empty()) name = std::filesystem::path(f).filename().string();
        } else {
            file = nami::readDictionary(dir + "/system/controlDict", "system/controlDict");
            gaugeDict = nami::findFunctionObject(*file, "gauges", name, &name);
            if (!gaugeDict)
                throw nami::InputError("system/controlDict: no function object of type 'gauges'" +
                                       (name.empty() ? std::string() : " named '" + name + "'") +
                                       " in 'functions' (or give -dict FILE)");
        }
        const nami::SurfaceGauges gauges(
            nami::readGaugeSettings(*gaugeDict, ctx.dx, {"type", "interval"}),
            nami::makeKernel(ctx.kernel, ctx.h), ctx.rho0);
        const auto times = nami::selectTimes(nami::listTimeDirectories(dir, "particles.vtu"),
                                             cl.get<std::string>("time"));
        if (times.empty())
            throw nami::InputError("sampleGauges: no time folder in '" + dir + "' matches -time " +
                                   cl.get<std::string>("time"));

        // The whole table first: a damaged time folder met halfway leaves no half table on
        // stdout, and -write replaces an older file only once every folder has been read.
        std::string table;
        for (const auto& line : nami::gaugeHeader(gauges.settings()))
            table += "# " + line + "\n";
        nami::TerminalProgress progress("sampleGauges", times.size(), "time folders");
        for (const auto& t : times) {
            nami::ParticleFileInfo info;
            const nami::Particles pa =
                nami::readParticlesVtu(dir + "/" + t.name + "/particles.vtu", &info);
            if (&t == &times.front()) { // the gauges inside the tank, as the solver asks
                nami::FunctionObjectContext tank;
                tank.setTankFrom(pa);
                const nami::Dictionary& list = gaugeDict->subDict("gauges");
                for (const auto& g : gauges.settings().gauges)
                    tank.requireInsideTank(list, g.name, g.x, "gauge '" + g.name + "'");
            }
            std::vector<double> row{info.time};
            for (double e : gauges.measure(pa))
                row.push_back(e);
            table += nami::formatRow(row) + "\n";
            progress.advance();
        }
        if (cl.has("write")) {
            const std::filesystem::path path = nami::postProcessingPath(
                dir, name + "Sampled", times.front().time, "surfaceElevation.dat");
            std::filesystem::create_directories(path.parent_path());
            nami::writeTextAtomically(path.string(), table);
        } else {
            std::fputs(table.c_str(), stdout);
        }
        return 0;
    });
}
