#include "nami/solver/CaseSettings.hpp"

#include "nami/core/InputError.hpp"
#include "nami/core/TimeDirectories.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/ParticleVtk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace nami {

namespace {
std::unique_ptr<Dictionary> readCaseFile(const std::string& caseDir, const std::string& rel) {
    const std::string path = caseDir + "/" + rel;
    if (!std::filesystem::exists(path))
        throw InputError(rel + ": file not found in case '" + caseDir + "'");
    return readDictionary(path, rel);
}
} // namespace

CaseDictionaries readCaseDictionaries(const std::string& caseDir) {
    CaseDictionaries c;
    c.caseDir = caseDir;
    c.controlDict = readCaseFile(caseDir, "system/controlDict");
    c.sphSchemes = readCaseFile(caseDir, "system/sphSchemes");
    c.fluidProperties = readCaseFile(caseDir, "constant/fluidProperties");
    return c;
}

ControlSettings readControlSettings(const Dictionary& d) {
    d.checkKeywords({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT",
                     "adjustTimeStep", "maxCourant", "maxDeltaT", "minDeltaT", "writeInterval",
                     "logInterval", "removeStraySplash", "functions"});
    ControlSettings c;
    c.startFrom = d.getChoiceOrDefault("startFrom", {"startTime", "latestTime"}, "startTime");
    c.startTime = d.getNonNegativeOrDefault("startTime", 0.0);
    // writeNow, noWriteNow and nextWrite are edited in while the run goes on (StopRequests).
    c.stopAt = d.getChoiceOrDefault("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"},
                                    "endTime");
    c.endTime = d.getPositive("endTime");
    if (c.endTime <= c.startTime) d.fail("endTime", "must be after startTime");
    c.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", true);
    if (c.adjustTimeStep)
        c.deltaT = d.getPositiveOrDefault("deltaT", 0.0);
    else
        c.deltaT = d.getPositive("deltaT");
    c.maxCourant = d.getPositiveOrDefault("maxCourant", 0.2);
    if (c.maxCourant > 1)
        d.fail("maxCourant", "must be <= 1 (acoustic Courant number; 0.2 is usual)");
    c.maxDeltaT = d.getPositiveOrDefault("maxDeltaT", 1e300);
    c.minDeltaT = d.getPositiveOrDefault("minDeltaT", 0.0);
    c.writeInterval = d.getPositive("writeInterval");
    c.logInterval = d.getPositiveOrDefault("logInterval", c.writeInterval / 10);
    c.removeStraySplash = d.getOrDefault<bool>("removeStraySplash", false);
    if (d.found("functions") && !d.isDict("functions"))
        d.fail("functions", "expects a sub-dictionary { name { type ...; } }");
    return c;
}

FluidProperties readFluidProperties(const Dictionary& d, double depth) {
    d.checkKeywords(
        {"rho0", "gamma", "g", "soundSpeed", "soundSpeedCoefficient", "referenceDepth"});
    FluidProperties f;
    f.rho0 = d.getPositiveOrDefault("rho0", 1000.0);
    f.gamma = d.getPositiveOrDefault("gamma", 7.0);
    if (f.gamma <= 1) d.fail("gamma", "must be > 1");
    f.g = d.getOrDefault<Vec2>("g", Vec2{0, -9.81});
    if (d.found("soundSpeed") && d.found("soundSpeedCoefficient"))
        d.fail("soundSpeedCoefficient", "conflicts with soundSpeed: give one of them");
    if (d.found("soundSpeed")) {
        f.c0 = d.getPositive("soundSpeed");
    } else {
        const double coef = d.getPositiveOrDefault("soundSpeedCoefficient", 10.0);
        const double ref = d.getPositiveOrDefault("referenceDepth", depth);
        if (!(ref > 0))
            d.fail("soundSpeedCoefficient",
                   "cannot derive the sound speed: no water in the case and no referenceDepth");
        f.c0 = coef * std::sqrt(norm(f.g) * ref);
    }
    return f;
}

MeasurementContext readMeasurementContext(const std::string& caseDir) {
    auto schemes = readCaseFile(caseDir, "system/sphSchemes");
    auto fluid = readCaseFile(caseDir, "constant/fluidProperties");
    auto times = listTimeDirectories(caseDir, "particles.vtu");
    if (times.empty())
        throw InputError(caseDir + ": no time folder with particles.vtu (run particleGen)");
    const std::string first = caseDir + "/" + times.front().name + "/particles.vtu";
    MeasurementContext m;
    m.rho0 = fluid->getPositiveOrDefault("rho0", 1000.0);
    m.dx = spacingFromMass(readParticlesVtu(first), m.rho0);
    const SchemeSettings s = readSchemeSettings(*schemes, m.dx);
    m.h = s.h;
    m.kernel = s.kernel;
    return m;
}

double spacingFromMass(const Particles& pa, double rho0) {
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) return std::sqrt(pa.m[i] / rho0);
    for (std::size_t i = 0; i < pa.size(); ++i)
        return std::sqrt(pa.m[i] / rho0);
    return 0;
}

void warnOfAnotherGeometrySpacing(const std::string& caseDir, double dx,
                                  const std::string& particleFile) {
    const std::string rel = "constant/geometryDict";
    if (!std::filesystem::exists(caseDir + "/" + rel)) return;
    try {
        const auto geometry = readDictionary(caseDir + "/" + rel, rel);
        if (!geometry->found("dx")) return;
        const double wanted = geometry->get<double>("dx");
        if (std::abs(wanted - dx) <= 1e-4 * dx) return;
        char what[320];
        std::snprintf(what, sizeof what,
                      "is %g m, but the particles of %s are %g m apart (from their mass): the "
                      "run goes on at %g m; run particleGen again for %g m",
                      wanted, particleFile.c_str(), dx, dx, wanted);
        geometry->warn("dx", what);
    } catch (const std::exception&) {
        // (the solver does not read the geometry: particleGen reports what is wrong with it)
    }
}

double waterDepth(const Particles& pa, double dx) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) lo = std::min(lo, pa.z[i]), hi = std::max(hi, pa.z[i]);
    return hi >= lo ? hi - lo + dx : 0;
}

double waterSurfaceLevel(const Particles& pa, double dx) {
    double hi = -1e300;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i)) hi = std::max(hi, pa.z[i]);
    return hi + 0.5 * dx;
}

} // namespace nami
