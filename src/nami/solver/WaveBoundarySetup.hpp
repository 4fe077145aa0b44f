#pragma once
// The wave boundaries a case asks for in constant/waveProperties (optional): the piston
// wavemaker (its motion, active absorption and volume compensation, restored from a saved
// state on a restart) and the absorbing zone, set on the simulation.
#include "nami/solver/CaseSettings.hpp"

#include <string>

namespace nami {

struct RestartState;

// Returns the header lines describing them ("" without the file). reference: the initial
// state's particles, where the still-water level is read (the current ones if null); saved:
// the restart state to restore from, or null.
std::string setUpWaveBoundaries(const std::string& caseDir, Simulation& sim, double depth,
                                const ControlSettings& ctl, const Particles* reference,
                                const RestartState* saved, double rho0);

} // namespace nami
