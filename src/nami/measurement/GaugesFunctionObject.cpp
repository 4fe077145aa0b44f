// Function object 'gauges': SurfaceGauges sampled in the run into
// postProcessing/<name>/<startTime>/surfaceElevation.dat.
//   gauges { type gauges; interval 0.01; gauges { G1 1.0; } zMin 0; zMax 1; ... }
#include "nami/io/TableFile.hpp"
#include "nami/measurement/GaugeTable.hpp"
#include "nami/measurement/SurfaceGauges.hpp"
#include "nami/solver/FunctionObject.hpp"
#include "nami/solver/Simulation.hpp"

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
    }
    void execute(Simulation& sim, double time) override {
        std::vector<double> row{time};
        for (double e : gauges_.measure(sim.particles()))
            row.push_back(e);
        table_.row(row);
    }

private:
    SurfaceGauges gauges_;
    TableFile table_;
};

const bool registered = registerFunctionObjectType<GaugesFunctionObject>("gauges");
} // namespace

} // namespace nami
