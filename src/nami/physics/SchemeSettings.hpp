#pragma once
// SchemeSettings: the numerical method, read from system/sphSchemes.
//
//   scheme        paper | standard   preset bundle (below); every part stays overridable
//   kernel        cubicSpline | wendlandC2 | quinticSpline
//   h | hdx | kernelRadius           smoothing length: in metres, as a ratio to dx (default 2),
//                                    or as the kernel's support radius (the paper: 0.03)
//   momentum      energyConserving   -sum m_b (p_a+p_b)/(rho_a rho_b) grad W   (paper eq. 1)
//                 monaghan           -sum m_b (p_a/rho_a^2 + p_b/rho_b^2 + Pi_ab) grad W
//   integrator    symplecticEuler    F^n -> v^{n+1} -> D(v^{n+1}) -> rho^{n+1} -> r^{n+1}
//                 predictorCorrector Monaghan's midpoint predictor-corrector (2 force passes)
//                 verlet             DualSPHysics-style Verlet, Euler step every 40
//   artificialViscosity { alpha 0.01; beta 0; }   Monaghan (1992); fluid-fluid only
//   densityDiffusion    { delta 0.1; model molteniColagrossi; }   fluid-fluid only (the
//                                   step then keeps to 0.25 h / (delta c0) too: Simulation.hpp):
//       model molteniColagrossi (default)  Molteni & Colagrossi (2009) with Fourtakas et al.'s
//                                          (2019) hydrostatic correction
//       model deltaSPH                     Antuono et al. (2010): the difference less its linear
//                                          part, from renormalised gradients (summed in the
//                                          momentum pass)
//   wallContact   yes | no | { radius 0.7; }     short-range push of a fluid particle off a
//                                                 wall particle closer than radius x dx
//                                                 (PairTerms.hpp); default yes, radius 0.7
//   precision     double | single   the pair passes' arithmetic (default double; single:
//                                   floats, half the register width and cheaper square roots
//                                   and divisions, separations and density differences kept
//                                   exact, positions, velocities, densities and time double;
//                                   solver/Interactions.hpp; not the default: see
//                                   tutorials/verticalSeawall/README.md, 60 s runs)
//
//   preset   momentum          integrator          alpha  delta
//   paper    energyConserving  symplecticEuler     0      0
//   standard monaghan          predictorCorrector  0.01   0
#include "nami/dictionary/Dictionary.hpp"

#include <string>

namespace nami {

enum class MomentumForm { EnergyConserving, Monaghan };
enum class IntegratorKind { SymplecticEuler, PredictorCorrector, Verlet };
enum class DiffusionModel { MolteniColagrossi, DeltaSPH };

struct SchemeSettings {
    std::string preset = "paper";
    std::string kernel = "wendlandC2";
    double h = 0;
    MomentumForm momentum = MomentumForm::EnergyConserving;
    IntegratorKind integrator = IntegratorKind::SymplecticEuler;
    double alpha = 0, beta = 0; // artificial viscosity
    double delta = 0;           // density diffusion (0: off)
    DiffusionModel diffusionModel = DiffusionModel::MolteniColagrossi;
    double contactRadius = 0.7;   // wall contact radius / dx (0: off)
    bool singlePrecision = false; // the pair passes' arithmetic in float

    std::string momentumName() const;
    std::string integratorName() const;
    // One line per setting, with where it came from, for the solver's header.
    std::string describe() const;
};

// Reads system/sphSchemes; dx is the particle spacing (for hdx).
SchemeSettings readSchemeSettings(const Dictionary& dict, double dx);

} // namespace nami
