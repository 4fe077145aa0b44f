// Function object 'gauges': SurfaceGauges sampled in the run into
// postProcessing/<name>/<startTime>/surfaceElevation.dat.
//   gauges { type gauges; interval 0.01; gauges { G1 1.0; } zMin 0; zMax 1; ... }
#include "nami/io/TableFile.hpp"
#include "nami/measurement/GaugeTable.hpp"
#include "nami/measurement/SurfaceGauges.hpp"
#include "nami/solver/FunctionObject.hpp"
#include "nami/solver/Simulation.hpp"

#include <cstdio>

namespace nami {

namespace {
class GaugesFunctionObject : public FunctionObject {
public:
    GaugesFunctionObject(const std::string& name, const Dictionary& d,
                         const FunctionObjectContext& ctx)
        : FunctionObject(name, d.getPositive("interval")),
          gauges_(readGaugeSettings(d, ctx.dx, {"type", "interval"}), makeKernel(ctx.kernel, ctx.h),
                  ctx.rho0),
          table_(postProcessingPath(ctx.caseDir, name, ctx.startTime, "surfaceElevation.dat")) {
        const Dictionary& list = d.subDict("gauges");
        for (const auto& g : gauges_.settings().gauges)
            ctx.requireInsideTank(list, g.name, g.x, "gauge '" + g.name + "'");
        writeGaugeHeader(table_, gauges_.settings());
        radius_ = kernelRadius(makeKernel(ctx.kernel, ctx.h));
        warned_.assign(gauges_.settings().gauges.size(), false);
    }
    void execute(Simulation& sim, double time) override {
        if (sim.hasPaddle()) warnOfThePaddle(sim.paddleFaceX(), sim.paddleDisplacement(time), time);
        std::vector<double> row{time};
        for (double e : gauges_.measure(sim.particles()))
            row.push_back(e);
        table_.row(row);
    }

private:
    SurfaceGauges gauges_;
    TableFile table_;
    double radius_;
    std::vector<bool> warned_;

    // The paddle's face closer to a gauge than the kernel radius puts its particles inside
    // the gauge's kernel sum, so the record no longer reads the water level. Its stroke and,
    // in a long run, the volume compensation's forward drift (which makes good the
    // overtopped water) bring it there: said once per gauge, the record kept.
    void warnOfThePaddle(double face, double displacement, double time) {
        const auto& gauges = gauges_.settings().gauges;
        for (std::size_t k = 0; k < gauges.size(); ++k) {
            if (warned_[k] || gauges[k].x - face >= radius_) continue;
            warned_[k] = true;
            std::fprintf(
                stderr,
                "Warning: function object '%s': at t = %g s the paddle's face (x = %.4g "
                "m, displaced %+.4g m) is within the kernel radius %.4g m of gauge '%s' "
                "(x = %g m): while it is this near, the gauge samples the paddle, not the water "
                "level (keep gauges a depth or more in front of the paddle's final "
                "face; volume compensation drifts it forward as water overtops)\n",
                name().c_str(), time, face, displacement, radius_, gauges[k].name.c_str(),
                gauges[k].x);
        }
    }
};

const bool registered = registerFunctionObjectType<GaugesFunctionObject>("gauges");
} // namespace

} // namespace nami
