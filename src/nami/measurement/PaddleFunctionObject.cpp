// Function object 'paddle': the wavemaker's motion as it was run, into
// postProcessing/<name>/<startTime>/paddle.dat (time X U Xabsorption Xcompensation): with
// active absorption or volume compensation the paddle's motion is known only once run, and
// a laboratory logs it too.
//   paddle { type paddle; interval 0.02; }
#include "nami/io/TableFile.hpp"
#include "nami/solver/FunctionObject.hpp"
#include "nami/solver/Simulation.hpp"

namespace nami {

namespace {
class PaddleFunctionObject : public FunctionObject {
public:
    PaddleFunctionObject(const std::string& name, const Dictionary& d,
                         const FunctionObjectContext& ctx)
        : FunctionObject(name, d.getPositive("interval")),
          table_(postProcessingPath(ctx.caseDir, name, ctx.startTime, "paddle.dat")) {
        d.checkKeywords({"type", "interval"});
        table_.comment("Piston wavemaker: displacement X and velocity U as run, and the part of X "
                       "that active absorption and volume compensation added [m, m/s]");
        table_.comment("time\tX\tU\tXabsorption\tXcompensation");
    }
    void execute(Simulation& sim, double time) override {
        if (!sim.hasPaddle()) return;
        table_.row({time, sim.paddleDisplacement(time), sim.paddleVelocity(time),
                    sim.absorptionDisplacement(time), sim.compensationDisplacement(time)});
    }

private:
    TableFile table_;
};

const bool registered = registerFunctionObjectType<PaddleFunctionObject>("paddle");
} // namespace

} // namespace nami
