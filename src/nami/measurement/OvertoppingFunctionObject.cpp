// Function object 'overtopping': counts the water crossing the control line at the
// landward edge of the crest, removes it from the computation once it is in the
// collection region behind the line, and writes
// postProcessing/<name>/<startTime>/overtopping.dat (time, cumulative volume per metre of
// wall, particle count), then the mean discharge over [averageFrom, averageTo].
//   overtopping { type overtopping; interval 0.01; line 5.3; averageFrom 10; averageTo 30;
//                 collectBeyond 5.3; }   (default: the line, so counted water cannot return
//                 and countOvertopping reproduces the count exactly from the snapshots)
#include "nami/io/TableFile.hpp"
#include "nami/measurement/OvertoppingCounter.hpp"
#include "nami/solver/FunctionObject.hpp"
#include "nami/solver/RestartState.hpp"
#include "nami/solver/Simulation.hpp"

#include <cmath>
#include <cstdio>

namespace nami {

namespace {
class OvertoppingFunctionObject : public FunctionObject {
public:
    OvertoppingFunctionObject(const std::string& name, const Dictionary& d,
                              const FunctionObjectContext& ctx)
        : FunctionObject(name, d.getPositive("interval")),
          counter_(d.get<double>("line"), ctx.rho0),
          table_(postProcessingPath(ctx.caseDir, name, ctx.startTime, "overtopping.dat")) {
        d.checkKeywords({"type", "interval", "line", "collectBeyond", "averageFrom", "averageTo"});
        ctx.requireInsideTank(d, "line", counter_.xLine(), "the control line");
        collect_ = d.getOrDefault<double>("collectBeyond", counter_.xLine());
        if (collect_ < counter_.xLine())
            d.fail("collectBeyond", "must not be seaward of the control line");
        from_ = d.getOrDefault<double>("averageFrom", ctx.startTime);
        to_ = d.getOrDefault<double>("averageTo", 1e300);
        if (to_ <= from_) d.fail("averageTo", "must be after averageFrom");
        if (d.found("averageFrom") && from_ >= ctx.endTime) {
            // (a run shortened by hand: said at its start, not only in its last line)
            char what[160];
            std::snprintf(what, sizeof what,
                          "%g s is not before endTime %g s: no mean discharge will come of it",
                          from_, ctx.endTime);
            d.warn("averageFrom", what);
        }
        table_.comment(
            "Overtopping through the control line x = " + std::to_string(counter_.xLine()) +
            " m; counted water leaves the computation beyond x = " + std::to_string(collect_) +
            " m");
        table_.comment("time\tvolume[m3/m]\tparticles");
    }
    void execute(Simulation& sim, double time) override {
        counter_.update(sim.particles());
        const Particles& pa = sim.particles();
        std::vector<char> remove(pa.size(), 0);
        bool any = false;
        for (std::size_t i = 0; i < pa.size(); ++i)
            if (pa.isFluid(i) && pa.x[i] >= collect_ && counter_.counted(pa.id[i]))
                remove[i] = 1, any = true;
        if (any) sim.removeOvertopped(remove);
        table_.row({time, counter_.volume(), double(counter_.count())});
        t_.push_back(time), v_.push_back(counter_.volume());
    }
    // A splash particle past the line, taken out before the next count, went over the wall:
    // counted here, so the count from the snapshots (countOvertopping) is the same.
    void claimRemoved(const Particles& pa, std::vector<char>& marks) override {
        std::vector<std::int64_t> ids;
        std::vector<double> masses;
        for (std::size_t i = 0; i < pa.size(); ++i)
            if ((marks[i] == Simulation::strayRemoval ||
                 marks[i] == Simulation::overWallsRemoval) &&
                pa.isFluid(i) && (pa.x[i] >= counter_.xLine() || counter_.counted(pa.id[i]))) {
                marks[i] = Simulation::overtoppedRemoval;
                ids.push_back(pa.id[i]), masses.push_back(pa.m[i]);
            }
        counter_.countVanished(ids, masses); // those not counted yet
    }
    void finish(double time) override {
        const double q = meanDischarge(t_, v_, from_, std::min(to_, time));
        const std::string line = dischargeSummary(q, from_, std::min(to_, time), counter_.count(),
                                                  counter_.volume(), time);
        table_.comment(line);
        std::printf("Overtopping '%s': %s\n", name().c_str(), line.c_str());
    }

    std::string stateEntries() const override {
        std::string s = "volume " + exactNumber(counter_.volume()) + ";\ncounted (";
        for (const std::int64_t id : counter_.countedIds())
            s += " " + std::to_string(id);
        s += " );\ntimes (";
        for (const double t : t_)
            s += " " + exactNumber(t);
        s += " );\nvolumes (";
        for (const double v : v_)
            s += " " + exactNumber(v);
        return s + " );\n";
    }
    void restoreState(const Dictionary& d) override {
        d.checkKeywords({"volume", "counted", "times", "volumes"});
        std::vector<std::int64_t> ids;
        for (const double id : d.get<std::vector<double>>("counted"))
            ids.push_back(std::int64_t(id));
        counter_.restore(ids, d.getNonNegative("volume"));
        t_ = d.get<std::vector<double>>("times");
        v_ = d.get<std::vector<double>>("volumes");
        if (t_.size() != v_.size()) d.fail("volumes", "must have as many entries as 'times'");
    }

private:
    OvertoppingCounter counter_;
    TableFile table_;
    double collect_ = 0, from_ = 0, to_ = 0;
    std::vector<double> t_, v_;
};

const bool registered = registerFunctionObjectType<OvertoppingFunctionObject>("overtopping");
} // namespace

} // namespace nami
