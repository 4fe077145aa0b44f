// countOvertopping: the overtopping volume through the control line from a case's saved
// time folders, with the same counter as the in-run 'overtopping' function object.
// What it sees: a particle is counted at the first snapshot that finds it at x >= line,
// or at the first snapshot it is missing from after being seen seaward (the solver
// removes water only after counting it, in the collection region behind the line). With
// the collection region starting at the line (the default) counted water never returns,
// and the count at every snapshot equals the solver's exactly. What it cannot see: with a
// collection region farther landward, a particle that crosses and comes back seaward
// within one write interval (the solver counts it, this utility does not); and between
// snapshots it knows nothing of timing: its record has the write interval's resolution.
#include "nami/core/CommandLine.hpp"
#include "nami/core/InputError.hpp"
#include "nami/core/TerminalProgress.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableFile.hpp"
#include "nami/measurement/OvertoppingCounter.hpp"
#include "nami/solver/CaseSettings.hpp"
#include "nami/solver/FunctionObject.hpp"

#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return nami::runGuarded("countOvertopping", [&] {
        nami::CommandLine cl(
            "countOvertopping",
            "Overtopping volume per metre of wall from saved time folders; a table on "
            "stdout (time, cumulative volume [m3/m], particles) and the mean discharge.");
        cl.options().add_options()(
            "line", po::value<double>(),
            "control line x [m] (default: the 'overtopping' function object's)")(
            "name", po::value<std::string>(),
            "which overtopping function object (default: the first)")(
            "from", po::value<double>(), "start of the averaging window [s]")(
            "to", po::value<double>(), "end of the averaging window [s]")(
            "time", po::value<std::string>()->default_value("all"),
            "times: A:B, A:, :B, latestTime, all");
        if (!cl.parse(argc, argv)) return 0;
        const std::string dir = cl.caseDir();
        const nami::MeasurementContext ctx = nami::readMeasurementContext(dir);
        double line = 0, from = -1e300, to = 1e300;
        bool haveLine = cl.has("line");
        if (haveLine) line = cl.get<double>("line");
        auto control = nami::readDictionary(dir + "/system/controlDict", "system/controlDict");
        const std::string name = cl.has("name") ? cl.get<std::string>("name") : "";
        const nami::Dictionary* lineDict = nullptr; // where the line came from, if not -line
        if (const nami::Dictionary* fo = nami::findFunctionObject(*control, "overtopping", name)) {
            if (!haveLine) line = fo->get<double>("line"), haveLine = true, lineDict = fo;
            from = fo->getOrDefault<double>("averageFrom", from);
            to = fo->getOrDefault<double>("averageTo", to);
        }
        if (!haveLine)
            throw nami::InputError("countOvertopping: no -line given and no 'overtopping' function "
                                   "object in system/controlDict");
        if (cl.has("from")) from = cl.get<double>("from");
        if (cl.has("to")) to = cl.get<double>("to");
        if (from >= to) {
            char msg[160];
            std::snprintf(msg, sizeof msg, "countOvertopping: -from %g is not before -to %g", from,
                          to);
            throw nami::InputError(msg);
        }

        const auto times = nami::selectTimes(nami::listTimeDirectories(dir, "particles.vtu"),
                                             cl.get<std::string>("time"));
        if (times.empty())
            throw nami::InputError("countOvertopping: no time folder matches -time " +
                                   cl.get<std::string>("time"));
        nami::OvertoppingCounter counter(line, ctx.rho0);
        std::unordered_map<std::int64_t, double> seaward; // fluid ids last seen seaward, with mass
        std::vector<double> t, v;
        // The whole table first: a damaged time folder met halfway leaves no half table.
        std::string table;
        {
            char head[128];
            std::snprintf(head, sizeof head,
                          "# Overtopping through the control line x = %g m, from saved time "
                          "folders\n",
                          line);
            table += head;
        }
        table += "# time\tvolume[m3/m]\tparticles\n";
        nami::TerminalProgress progress("countOvertopping", times.size(), "time folders");
        for (const auto& td : times) {
            nami::ParticleFileInfo info;
            const nami::Particles pa =
                nami::readParticlesVtu(dir + "/" + td.name + "/particles.vtu", &info);
            if (&td == &times.front()) { // the line inside the tank, as the solver asks
                nami::FunctionObjectContext tank;
                tank.setTankFrom(pa);
                if (lineDict)
                    tank.requireInsideTank(*lineDict, "line", line, "the control line");
                else
                    tank.requireInsideTank("countOvertopping: -line", line, "the control line");
            }
            std::unordered_map<std::int64_t, double> present;
            for (std::size_t i = 0; i < pa.size(); ++i)
                if (pa.isFluid(i)) present[pa.id[i]] = pa.m[i];
            std::vector<std::int64_t> goneIds;
            std::vector<double> goneMass;
            for (const auto& [id, m] : seaward)
                if (!present.count(id)) goneIds.push_back(id), goneMass.push_back(m);
            counter.countVanished(goneIds, goneMass);
            counter.update(pa);
            seaward.clear();
            for (std::size_t i = 0; i < pa.size(); ++i)
                if (pa.isFluid(i) && !counter.counted(pa.id[i])) seaward[pa.id[i]] = pa.m[i];
            table += nami::formatRow({info.time, counter.volume(), double(counter.count())}) + "\n";
            t.push_back(info.time), v.push_back(counter.volume());
            progress.advance();
        }
        const double q = nami::meanDischarge(t, v, from, to);
        table += "# " +
                 nami::dischargeSummary(q, std::max(from, t.front()), std::min(to, t.back()),
                                        counter.count(), counter.volume(), t.back()) +
                 "\n";
        std::fputs(table.c_str(), stdout);
        return 0;
    });
}
