#pragma once
// Reading a case's settings for the solver:
//   constant/fluidProperties  rho0 1000; gamma 7; g (0 -9.81);
//                             soundSpeed 30;  or  soundSpeedCoefficient 10; [referenceDepth 0.5;]
//                             (c0 = coefficient sqrt(g depth); depth defaults to the height of
//                             the water in 0/particles.vtu)
//   system/sphSchemes         SchemeSettings.hpp
//   system/controlDict        ControlSettings below
#include "nami/dictionary/Dictionary.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/solver/Simulation.hpp"

#include <memory>
#include <string>

namespace nami {

struct ControlSettings {
    std::string startFrom = "startTime"; // startTime | latestTime
    std::string stopAt = "endTime";      // the others act when edited in during a run
    double startTime = 0, endTime = 0;
    double deltaT = 0; // fixed step, or the first step when adjustTimeStep
    bool adjustTimeStep = true;
    double maxCourant = 0.2, maxDeltaT = 1e300;
    double minDeltaT = 0; // a step below this is a collapse; 0: 1/1000 of the acoustic step
    double writeInterval = 0;
    double logInterval = 0; // progress lines and energy rows; default writeInterval/10
    // A splash or film particle (little water around it) whose density leaves the
    // plausible band is taken out and booked as 'removed otherwise' instead of stopping
    // the run (Simulation::removeStraySplash); off: it stops the run.
    bool removeStraySplash = false;
};

struct FluidProperties {
    double rho0 = 1000, gamma = 7, c0 = 0;
    Vec2 g{0, -9.81};
};

// Dictionaries of a case, each read once with its path for messages.
struct CaseDictionaries {
    std::string caseDir;
    std::unique_ptr<Dictionary> controlDict, sphSchemes, fluidProperties;
};

CaseDictionaries readCaseDictionaries(const std::string& caseDir);

ControlSettings readControlSettings(const Dictionary& controlDict);

// 'waterDepth' is used when the sound speed is derived and no referenceDepth is given.
FluidProperties readFluidProperties(const Dictionary& dict, double waterDepth);

// What a measurement needs of a case (kernel, spacing, rho0), derived exactly as the
// solver derives it, from 0/particles.vtu (or the first time folder), system/sphSchemes and
// constant/fluidProperties; so post utilities reproduce the in-run numbers.
struct MeasurementContext {
    double dx = 0, rho0 = 1000, h = 0;
    std::string kernel;
};
MeasurementContext readMeasurementContext(const std::string& caseDir);

// Initial particle spacing from the fluid particles' mass: m = rho0 dx^2.
double spacingFromMass(const Particles& pa, double rho0);
// A warning on stderr when constant/geometryDict's dx is not the spacing 'dx' of the
// particles the run starts from (dx changed, particleGen not run again: the run would go
// on at the old resolution without a word). Nothing without a geometryDict or its dx.
void warnOfAnotherGeometrySpacing(const std::string& caseDir, double dx,
                                  const std::string& particleFile);
// Height of the water column (max z - min z + dx) of the fluid particles.
double waterDepth(const Particles& pa, double dx);
// z of the still surface: the top fluid particles' z + dx/2.
double waterSurfaceLevel(const Particles& pa, double dx);

} // namespace nami
