#pragma once
// FunctionObject: a measurement run inside the time loop at its own interval, writing
// postProcessing/<name>/<startTime>/<file>.dat. Declared in system/controlDict:
//   functions { <name> { type <type>; interval <s>; ... } }
// The measurement classes behind them are the ones the post utilities use.
#include "nami/dictionary/Dictionary.hpp"
#include "nami/particles/Particles.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace nami {

class Simulation;

struct FunctionObjectContext {
    std::string caseDir;
    double startTime = 0;
    double dx = 0;
    double rho0 = 1000;
    double h = 0;
    std::string kernel;
    // The x range the tank's walls span (their particles); measurements must lie inside.
    double tankXMin = -1e300, tankXMax = 1e300;
    double endTime = 1e300; // the run's (controlDict), for windows that would hold no time
    // The x range from the wall particles of 'pa' (the paddle where it stands in pa).
    void setTankFrom(const Particles& pa);
    // Fails on 'keyword' of 'd' if x is outside the tank's walls.
    void requireInsideTank(const Dictionary& d, const std::string& keyword, double x,
                           const std::string& what) const;
    // The same words for a place given on a utility's command line (InputError).
    void requireInsideTank(const std::string& option, double x, const std::string& what) const;
};

class FunctionObject {
public:
    FunctionObject(std::string name, double interval)
        : name_(std::move(name)), interval_(interval) {}
    virtual ~FunctionObject() = default;
    const std::string& name() const { return name_; }
    double interval() const { return interval_; }
    // Called at t = start, start + interval, ... A function object may change the
    // simulation (the overtopping counter removes the water it has counted).
    virtual void execute(Simulation& sim, double time) = 0;
    // Called in the step where the solver is about to take out the fluid particles marked
    // Simulation::strayRemoval or overWallsRemoval in 'marks' (stray splash, splash thrown
    // over the walls): an object that accounts for water
    // leaving may claim some, marking them Simulation::overtoppedRemoval (the overtopping
    // counter: those it has counted or that are past its line have overtopped).
    virtual void claimRemoved(const Particles& /*pa*/, std::vector<char>& /*marks*/) {}
    // Called once after the last step (summaries such as a mean discharge).
    virtual void finish(double /*time*/) {}
    // Restart support: "keyword value;" lines describing what the object has accumulated
    // (written to <T>/uniform/time), and their restoration on a restart. Stateless objects
    // keep these defaults.
    virtual std::string stateEntries() const { return ""; }
    virtual void restoreState(const Dictionary& /*state*/) {}

private:
    std::string name_;
    double interval_;
};

using FunctionObjectFactory = std::function<std::unique_ptr<FunctionObject>(
    const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx)>;

// Registration: one line per type, in the type's own .cpp file (see
// registerFunctionObjectType below).
bool registerFunctionObject(const std::string& type, FunctionObjectFactory factory);
std::vector<std::string> functionObjectTypes();

// The one-line registration of a type T constructible from (name, dict, context):
//   const bool registered = registerFunctionObjectType<GaugesFunctionObject>("gauges");
template <class T> bool registerFunctionObjectType(const std::string& type) {
    return registerFunctionObject(
        type, [](const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx) {
            return std::unique_ptr<FunctionObject>(std::make_unique<T>(name, d, ctx));
        });
}

// The entry of the controlDict's 'functions' of the given type (and name, if not empty);
// nullptr if there is none. Post utilities read their settings from it.
const Dictionary* findFunctionObject(const Dictionary& controlDict, const std::string& type,
                                     const std::string& name, std::string* foundName = nullptr);

// Builds every entry of the controlDict's 'functions' sub-dictionary.
std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary* functions,
                                                                 const FunctionObjectContext& ctx);

} // namespace nami
