#pragma once
// Simulation: the particle state and one time step of the chosen integrator.
// The time loop (writing, function objects, logs) lives in TimeLoop.
#include "nami/boundaries/ActiveAbsorption.hpp"
#include "nami/boundaries/DampingZone.hpp"
#include "nami/boundaries/PaddleMotion.hpp"
#include "nami/boundaries/VolumeCompensation.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/physics/SchemeSettings.hpp"
#include "nami/physics/TaitEos.hpp"
#include "nami/solver/Interactions.hpp"
#include "nami/solver/NeighbourOrigin.hpp"

#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace nami {

struct SimulationSettings {
    SchemeSettings scheme;
    TaitEos eos;
    Vec2 g{0, -9.81};
    double dx = 0;             // initial particle spacing
    double courant = 0.2;      // acoustic CFL: dt <= courant h / (c_max + v_max)
    double forceFactor = 0.25; // force criterion: dt <= forceFactor sqrt(h / a_max)
    // The density diffusion's own limit, dt <= diffusionFactor h / (delta c0): the term
    // diffuses rho with coefficient delta h c0, explicitly. Measured on the dam break (dx
    // 0.04 m, to 0.4 s, the step at its acoustic limit): Wendland C2 at h = 2 dx and 1.3 dx
    // and the cubic spline at 1.3 dx ran at delta x Courant = 0.3 and blew up at 0.4 (the
    // quintic spline at 0.4 and 0.6); 0.25 keeps off that edge, and binds only where
    // delta x maxCourant exceeds it (the tutorials: 0.1 at most, so their steps are as before).
    double diffusionFactor = 0.25;
};

struct EnergyBudget {
    double kinetic = 0, potential = 0, internal = 0;
    double total() const { return kinetic + potential + internal; }
};

class Simulation {
public:
    Simulation(const SimulationSettings& settings, Particles particles);

    // The time of the current state; step() advances it.
    double time() const { return time_; }
    void setTime(double t) { time_ = t; }
    // A moving piston wavemaker for the Paddle particles; their rest positions are taken
    // as the current ones minus X(time()).
    // On a restart, 'reference' (the particles at 'referenceTime', normally 0/) gives the
    // rest positions by id, so the paddle moves exactly as in the uninterrupted run.
    // 'absorber' (optional, its state already restored on a restart) corrects the motion so
    // that waves coming back to the paddle are absorbed; 'compensation' (optional, likewise)
    // drifts it forward to make good the overtopped water that removeOvertopped takes out.
    void setPaddle(std::shared_ptr<const PaddleMotion> motion, const Particles* reference = nullptr,
                   double referenceTime = 0, std::unique_ptr<ActiveAbsorption> absorber = nullptr,
                   std::unique_ptr<VolumeCompensation> compensation = nullptr);
    // The paddle's displacement X(t) (motion + absorption correction + volume drift); 0
    // without one.
    bool hasPaddle() const { return paddle_ != nullptr; }
    double paddleDisplacement(double t) const;
    double paddleVelocity(double t) const;
    // x of the paddle's front particles now (rest position + displacement).
    double paddleFaceX() const { return faceRest_ + paddleDisplacement(time_); }
    double absorptionDisplacement(double t) const {
        return absorber_ ? absorber_->displacement(t) : 0;
    }
    // The drift that makes good the removed volume (VolumeCompensation); 0 without it.
    double compensationDisplacement(double t) const {
        return compensation_ ? compensation_->displacement(t) : 0;
    }
    const VolumeCompensation* volumeCompensation() const { return compensation_.get(); }
    // The restart entries of the absorber and the volume compensation, each a
    // sub-dictionary ("" without either).
    std::string wavemakerStateEntries() const;
    void setDamping(const DampingZone& zone) { damping_ = zone; }

    // Takes the particles with remove[i] != 0 out of the computation (water that has
    // overtopped and been counted); they are booked in the ledger as 'overtopped'.
    void removeOvertopped(const std::vector<char>& remove);
    // What removeMarked does with a particle.
    // (overWallsRemoval: splash thrown over the walls; booked 'removed otherwise' as a stray
    // is, and counted apart: the walls too low for the flow, not the flow going unstable)
    enum Removal : char {
        notRemoved = 0,
        strayRemoval = 1,
        overtoppedRemoval = 2,
        overWallsRemoval = 3
    };
    // The particle ledger: fluid in the domain + overtopped + removed otherwise = initial.
    struct Ledger {
        std::size_t initial = 0, inDomain = 0, overtopped = 0, removedOther = 0;
        bool balanced() const { return inDomain + overtopped + removedOther == initial; }
    };
    Ledger ledger() const;
    void setLedgerHistory(std::size_t initial, std::size_t overtopped, std::size_t removedOther,
                          std::size_t removedOverWalls) {
        initialFluid_ = initial, overtopped_ = overtopped, removedStray_ = removedOther;
        removedOverWalls_ = removedOverWalls;
    }
    // Of the ledger's 'removed otherwise': the splash thrown over the walls.
    std::size_t removedOverWalls() const { return removedOverWalls_; }
    // Marks every stray splash particle strayRemoval: a fluid particle whose density has
    // left the plausible band (0.7-1.3 rho0, checkState) while it has little water around
    // it (the fluid's kernel sum, sum_b V_b W_ab with itself, below strayFluidSupport; ~1
    // inside the water, 0.4-0.5 for a film's or a jet's particle); one line per marked
    // particle, in index order, in 'lines' (id, position, velocity, density, support) for
    // the log. A particle with water all round it is left for checkState, as is one gone out
    // through a wall; splash thrown over the walls (beyond the outermost wall particles above
    // the highest, or out of the domain with its flight traced back over them) is marked
    // overWallsRemoval.
    static constexpr double strayFluidSupport = 0.75;
    std::vector<char> findStraySplash(std::vector<std::string>& lines) const;
    // Takes out the particles marked strayRemoval (booked 'removed otherwise') and
    // overtoppedRemoval (booked 'overtopped', and made good by the volume compensation).
    void removeMarked(const std::vector<char>& marks);

    void step(double dt);
    // Called when the state is written: the verlet integrator restarts its sequence with an
    // Euler step, as a run restarted from the written state must (it has no v^{n-1}).
    void markRestartPoint() { verletCount_ = 0; }
    // Where the cell stencil was built from (empty: to be rebuilt from the positions), for
    // the time folder; a restarted run restores it, so its stencil and every sum over
    // neighbours are the uninterrupted run's: restarts are bit-identical.
    NeighbourOrigin neighbourOrigin() const;
    // "" when restored, else what does not fit this state (for the caller's message).
    std::string restoreNeighbourOrigin(const NeighbourOrigin& origin);
    // Frees the cell stencil while a time folder is written (the write's arrays take its
    // place at the memory peak); the next pass rebuilds the very same stencil from the same
    // build positions, so a run's results do not depend on when it writes.
    void releaseNeighbourList();
    // Largest fluid acceleration of the last force pass (it limits the next step).
    double maxAcceleration() const { return maxAcc_; }
    // Fluid particle-evaluations that felt the wall-contact term (PairTerms.hpp) so far:
    // how often a wall would otherwise have been pressed into (0 in a settled flow).
    long wallContacts() const { return wallContacts_; }
    void setMaxAcceleration(double a) { maxAcc_ = a; }
    // The fluid particle with the largest acceleration: id, position, speed, for messages.
    std::string describeMostAccelerated() const;
    // The largest stable step for the current state (acoustic, force and, with density
    // diffusion, the diffusion's criteria).
    double stableTimeStep() const;
    // The density diffusion's limit on the step (1e300 without diffusion).
    double diffusionTimeStep() const;

    const Particles& particles() const { return pa_; }
    const SimulationSettings& settings() const { return settings_; }
    const Kernel& kernel() const { return kernel_; }
    double maxSpeed() const;
    EnergyBudget energy() const;

    // What checkState found: nothing (message ""), or the first unsound fluid particle's
    // problem and a message saying what is wrong, where (id, position).
    struct StateCheck {
        enum class Problem {
            None,
            NonFinite,       // a non-finite position, velocity or density
            OverTheWalls,    // out of the walls' bounding box, having gone over their top
            ThroughAWall,    // out of the walls' bounding box otherwise
            DensityOutOfBand // rho outside 0.7-1.3 rho0
        } problem = Problem::None;
        std::string message;
        bool sound() const { return problem == Problem::None; }
    };
    StateCheck checkState() const;

private:
    // What the loops between two steps ask of the state, found in one loop over the
    // particles where five loops of their own did (each a team run): the stencil's check for
    // a rebuild (refreshNeighbours), the time step's largest density and speed
    // (stableTimeStep), checkState's first counts and the ledger's count of fluid. Made at
    // the end of step(), or when first asked after a change of the particles (compact(),
    // buildNeighbours(), setPaddle()); a step's refresh takes it and drops it, so that
    // nothing asked within a step reads a state the step has since changed.
    struct StateSummary {
        double maxMove2 = 0;          // the fluid's largest squared move since the stencil's build
        double maxRho = 0, maxV2 = 0; // of the fluid (maxRho rho0 at least: stableTimeStep's)
        long suspects = 0;            // fluid particles checkState's comparisons call unsound
        long overTheWalls = 0;        // fluid beyond the walls' outer line above their top
        long fluid = 0;               // fluid particles (the ledger's 'in the domain')
        StateSummary with(const StateSummary& other) const; // both parts' summary
    };
    const StateSummary& summary() const;
    // The summary's part over the particles [begin, end) (a thread's, in a team run), and the
    // summary of all the parts kept (what summary() returns until it is dropped).
    StateSummary summaryOver(int begin, int end) const;
    void keepSummary(const StateSummary& all) const;
    void dropSummary() { summaryValid_ = false; }
    mutable StateSummary summary_;
    mutable bool summaryValid_ = false;
    // The per-particle parts of the summary over [begin, end) (bounds: checkState's density
    // band and domain, the walls' outer line and top).
    static StateSummary summarise(int begin, int end, const int* type, const double* x,
                                  const double* z, const double* xBuild, const double* zBuild,
                                  const double* vx, const double* vz, const double* rho,
                                  const double bounds[8]);
    double paddleMove2() const; // the largest squared move of the paddle's particles
    bool wentOverTheWalls(std::size_t i) const; // (checkState's message, findStraySplash)
    // The fluid particles (ids) checkState has seen beyond the walls' outer line above their
    // top: splash gone over the walls (wentOverTheWalls).
    mutable std::unordered_set<std::int64_t> seenOverTheWalls_;
    SimulationSettings settings_;
    Kernel kernel_;
    InteractionParams prm_;
    DiffusionTerm diffusion_ = DiffusionTerm::None; // which density diffusion, if any
    Particles pa_;
    CellStencil stencil_;
    // A rebuild's cells (their order, by id within a cell, is the particles' new order) and
    // reordering scratch, kept for the next one (fresh pages at every rebuild were most of
    // the run's page faults, serial); freed with the stencil.
    CellList cells_;
    PermuteScratch permuteScratch_;
    std::vector<double> ax_, az_, D_;
    std::vector<double> wallPressure_; // updateWallPressure's scratch
    // The pair passes' per-particle inputs, copies and sums, in their precision
    // (settings' sphSchemes precision: single or double; the other stays empty).
    template <class S> struct PassFactors {
        ParticleFactorsOf<S> momentum;
        DensityRateFactorsOf<S> density;
    };
    PassFactors<double> doubleFactors_;
    PassFactors<float> singleFactors_;
    template <class S> void momentumPass(PassFactors<S>& f, bool releaseAtStepStart);
    // (before, after: loops of the integrator's own in the density pass's run of the team,
    // computeDensityRate)
    template <class S> void densityPass(PassFactors<S>& f, OwnLoop before, OwnLoop after);
    void densityRate(OwnLoop before = {}, OwnLoop after = {});
    double paddleAcceleration_ = 0; // of the paddle's particles (the other walls are fixed)
    std::vector<double> x0_, z0_, vx0_, vz0_, rho0_; // start-of-step copies (two-stage schemes)
    double maxAcc_ = 0;
    long wallContacts_ = 0;
    double domainX0_ = -1e300, domainX1_ = 1e300, domainZ0_ = -1e300; // walls' box + margin
    double wallsX0_ = -1e300, wallsX1_ = 1e300, wallTop_ = 1e300;     // the wall particles' extent
    double time_ = 0;
    std::shared_ptr<const PaddleMotion> paddle_;
    std::vector<int> paddleIndex_;    // the paddle's particles in memory, and
    std::vector<double> paddleRestX_; // their rest positions (kept per paddle particle only)
    std::unordered_map<std::int64_t, double> paddleRestById_;
    void indexPaddle();   // paddleIndex_ and paddleRestX_ for the order in memory
    double faceRest_ = 0; // rest x of the paddle's front particles
    std::unique_ptr<ActiveAbsorption> absorber_;
    std::unique_ptr<VolumeCompensation> compensation_;
    // Verlet cells: each particle's candidates are the 3 x 3 cells (of side radius + skin)
    // around it at the build positions, rebuilt when a particle has moved skin/2 since the
    // last build; particles are sorted by (cell, id) at each rebuild.
    double skin_ = 0;
    bool listValid_ = false;
    bool listReleased_ = false; // valid, but its rows freed (releaseNeighbourList)
    std::vector<double> xBuild_, zBuild_;
    std::size_t initialFluid_ = 0, overtopped_ = 0, removedStray_ = 0;
    std::size_t removedOverWalls_ = 0; // of removedStray_
    void refreshNeighbours();
    void compact(const std::vector<std::size_t>& keep); // keeps only these, in this order
    void buildNeighbours();                             // from xBuild_, zBuild_
    DampingZone damping_;
    void movePaddle(double t);
    long verletCount_ = 0;

    // The stencil refreshed, then the pressures and accelerations at the present state (one
    // run of the team: momentumPass), with 'density' the density rates too; releaseAtStepStart:
    // the wall contact's release judged on the step's starting velocities (vx0_, vz0_).
    void interact(bool density, bool releaseAtStepStart = false);
    void symplecticEuler(double dt);
    // Whether step() moves particles after its integrator (the paddle, a damping zone): a
    // summary the integrator made in its last loop is then dropped and made again.
    bool movesAfterIntegrator() const;
    // v += dt a for the fluid particles among [begin, end)
    static void updateVelocities(int begin, int end, double dt, const int* type, const double* ax,
                                 const double* az, double* vx, double* vz);
    // rho += dt D, r += dt v for the fluid particles among [begin, end)
    static void advanceDensityAndPosition(int begin, int end, double dt, const int* type,
                                          const double* D, const double* vx, const double* vz,
                                          double* rho, double* x, double* z);
    void predictorCorrector(double dt);
    void verlet(double dt);
    void saveStartOfStep();
};

} // namespace nami
