#include "nami/solver/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <type_traits>
#include <unordered_map>

namespace nami {

// The reductions' combination of a maximum.
static constexpr auto largest = [](double a, double b) { return std::max(a, b); };

Simulation::Simulation(const SimulationSettings& settings, Particles particles)
    : settings_(settings), kernel_(makeKernel(settings.scheme.kernel, settings.scheme.h)),
      pa_(std::move(particles)) {
    prm_.eos = settings.eos;
    prm_.g = settings.g;
    prm_.alpha = settings.scheme.alpha;
    prm_.beta = settings.scheme.beta;
    prm_.diffusion = settings.scheme.delta * settings.scheme.h * settings.eos.c0;
    diffusion_ = settings.scheme.delta <= 0 ? DiffusionTerm::None
                 : settings.scheme.diffusionModel == DiffusionModel::DeltaSPH
                     ? DiffusionTerm::DeltaSPH
                     : DiffusionTerm::MolteniColagrossi;
    prm_.contactRadius = settings.scheme.contactRadius * settings.dx;
    prm_.contactStrength =
        prm_.contactRadius > 0 ? settings.eos.c0 * settings.eos.c0 / prm_.contactRadius : 0;
    const std::size_t n = pa_.size();
    ax_.assign(n, 0), az_.assign(n, 0), D_.assign(n, 0);
    initialFluid_ = pa_.count(ParticleType::Fluid);
    skin_ = 0.1 * kernelRadius(kernel_);
    // A fluid particle this far outside every wall particle has gone through a wall.
    const double margin = 2 * kernelRadius(kernel_);
    double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (std::size_t i = 0; i < n; ++i)
        if (!pa_.isFluid(i))
            x0 = std::min(x0, pa_.x[i]), x1 = std::max(x1, pa_.x[i]), z0 = std::min(z0, pa_.z[i]),
            z1 = std::max(z1, pa_.z[i]);
    if (x1 >= x0)
        domainX0_ = x0 - margin, domainX1_ = x1 + margin, domainZ0_ = z0 - margin, wallsX0_ = x0,
        wallsX1_ = x1, wallTop_ = z1;
    refreshNeighbours(); // sorted as a restart from this state sorts it
    interact(false);     // accelerations of the initial state, for the first time step
}

// Rebuilds the cell stencil when some particle has moved more than skin/2 since the last
// build (then no pair within the kernel radius can be missing from it).
void Simulation::refreshNeighbours() {
    if (listValid_ && listReleased_) // the freed stencil again, as it was
        stencil_.build(xBuild_, zBuild_, pa_.type, kernelRadius(kernel_) + skin_);
    listReleased_ = false;
    if (listValid_) {
        // (the summary from the step's end; dropped, as the step goes on to move the
        // particles. The paddle's particles moved since: asked apart.)
        const double maxMove2 = std::max(summary().maxMove2, paddleMove2());
        dropSummary();
        if (4 * maxMove2 < skin_ * skin_) return;
    }
    xBuild_ = pa_.x; // (into the old build positions' storage: no second copy in memory)
    zBuild_ = pa_.z;
    buildNeighbours();
}

// The stencil from positions (xBuild_, zBuild_), in memory order: the particles are first
// sorted by their cells there, so that neighbours are neighbours in memory too, and within
// a cell by id. The order, the stencil's runs and so the order of every sum over
// neighbours are then a function of the build positions and the ids alone, not of the
// order memory had: a restarted run that builds from the same origin (NeighbourOrigin)
// sums as this one.
void Simulation::buildNeighbours() {
    dropSummary(); // (the moves are counted from this build on)
    const double radius = kernelRadius(kernel_) + skin_;
    CellList& cells = cells_;
    cells.build(xBuild_, zBuild_, CellStencil::cellSize(radius));
    std::vector<int>& order = cells.sorted(); // (sorted by id within each cell below)
    {
        const auto& cs = cells.cellStart();
        const std::int64_t* id = pa_.id.data();
        forEachCellInShares(cells, [&](int c) {
            std::sort(order.begin() + cs[std::size_t(c)], order.begin() + cs[std::size_t(c) + 1],
                      [id](int a, int b) { return id[a] < id[b]; });
        });
    }
    // Everything kept per particle, so that a rebuild may come at any pass of a step.
    std::vector<std::vector<double>*> alongside;
    for (std::vector<double>* v :
         {&vx0_, &vz0_, &rho0_, &x0_, &z0_, &ax_, &az_, &D_, &xBuild_, &zBuild_})
        if (v->size() == order.size()) alongside.push_back(v);
    pa_.permute(order, permuteScratch_, alongside);
    indexPaddle();
    stencil_.build(cells, xBuild_, zBuild_, pa_.type); // (the same cells, now in order)
    listValid_ = true;
    listReleased_ = false;
}

NeighbourOrigin Simulation::neighbourOrigin() const {
    NeighbourOrigin o;
    if (!listValid_ || xBuild_.size() != pa_.size()) return o; // rebuilt from the positions
    o.x.reserve(pa_.size()), o.z.reserve(pa_.size());
    for (const std::size_t i : pa_.idOrder())
        o.x.push_back(xBuild_[i]), o.z.push_back(zBuild_[i]);
    return o;
}

void Simulation::releaseNeighbourList() {
    if (!listValid_) return;
    stencil_.release();
    cells_.release();
    permuteScratch_.release();
    listReleased_ = true;
}

std::string Simulation::restoreNeighbourOrigin(const NeighbourOrigin& o) {
    if (o.size() == 0) return ""; // the constructor built from the positions, as it should
    if (o.size() != pa_.size())
        return "holds " + std::to_string(o.size()) + " particles, the state " +
               std::to_string(pa_.size());
    xBuild_.resize(pa_.size()), zBuild_.resize(pa_.size());
    const std::vector<std::size_t> order = pa_.idOrder();
    for (std::size_t k = 0; k < order.size(); ++k)
        xBuild_[order[k]] = o.x[k], zBuild_[order[k]] = o.z[k];
    // An origin farther than skin/2 from the positions is safe: the next pass's check
    // rebuilds from the positions, as the uninterrupted run did at that step.
    buildNeighbours();
    return "";
}

void Simulation::removeOvertopped(const std::vector<char>& remove) {
    std::vector<char> marks(remove.size(), notRemoved);
    for (std::size_t i = 0; i < remove.size(); ++i)
        if (remove[i]) marks[i] = overtoppedRemoval;
    removeMarked(marks);
}

void Simulation::removeMarked(const std::vector<char>& marks) {
    std::vector<std::size_t> kept;
    kept.reserve(pa_.size());
    double volume = 0; // overtopped, per metre width
    for (std::size_t i = 0; i < pa_.size(); ++i) {
        if (marks[i] != notRemoved && pa_.isFluid(i)) {
            if (marks[i] == overtoppedRemoval)
                ++overtopped_, volume += pa_.m[i] / prm_.eos.rho0;
            else
                ++removedStray_, removedOverWalls_ += marks[i] == overWallsRemoval;
            continue;
        }
        kept.push_back(i);
    }
    if (kept.size() == pa_.size()) return;
    if (compensation_ && volume > 0) compensation_->addVolume(volume);
    compact(kept);
}

void Simulation::compact(const std::vector<std::size_t>& keep) {
    std::vector<std::vector<double>*> alongside;
    for (std::vector<double>* v : {&vx0_, &vz0_, &rho0_, &ax_, &az_, &D_})
        if (!v->empty()) alongside.push_back(v);
    pa_.permute(keep, permuteScratch_, alongside); // a permutation onto a subset: compaction
    indexPaddle();
    listValid_ = false;
    dropSummary();
}

Simulation::Ledger Simulation::ledger() const {
    Ledger l;
    l.initial = initialFluid_;
    // Counted afresh (the ledger's check must not trust a counter kept alongside): the
    // summary's count of the state as it is.
    l.inDomain = std::size_t(summary().fluid);
    l.overtopped = overtopped_;
    l.removedOther = removedStray_; // stray splash (and splash thrown over the walls)
    return l;
}

void Simulation::interact(bool density, bool releaseAtStepStart) {
    refreshNeighbours();
    if (settings_.scheme.singlePrecision) // (the pressures in the momentum pass's run)
        momentumPass(singleFactors_, releaseAtStepStart);
    else
        momentumPass(doubleFactors_, releaseAtStepStart);
    if (density) densityRate();
}

template <class S> void Simulation::momentumPass(PassFactors<S>& f, bool releaseAtStepStart) {
    const std::vector<double>* releaseVx = releaseAtStepStart ? &vx0_ : nullptr;
    const std::vector<double>* releaseVz = releaseAtStepStart ? &vz0_ : nullptr;
    std::visit(
        [&](const auto& k) {
            using K = std::decay_t<decltype(k)>;
            f.momentum.prepare(pa_, prm_.eos,
                               prm_.alpha > 0 || prm_.beta > 0); // (filled by the pass)
            // The delta-SPH diffusion's gradients come from this pass (same positions and
            // densities as the density pass that follows).
            const bool gradient = diffusion_ == DiffusionTerm::DeltaSPH;
            std::vector<S>*gx = nullptr, *gz = nullptr;
            if (gradient) {
                f.density.gradRhoX.resize(pa_.size());
                f.density.gradRhoZ.resize(pa_.size());
                gx = &f.density.gradRhoX, gz = &f.density.gradRhoZ;
            }
            const bool ec = settings_.scheme.momentum == MomentumForm::EnergyConserving;
            const bool viscous = prm_.alpha > 0 || prm_.beta > 0;
            // The pressures first, each thread over its particles: the fluid's from the
            // equation of state, then the walls' from the fluid's around them (once every
            // thread's are known), stored once every thread has read them; in the pass's run
            // of the team, two runs a step fewer than in runs of their own (dam break dx 0.02,
            // 2 threads: see bench/README.md).
            const WallPressureExtrapolation<K> walls(pa_, stencil_, k, prm_, paddleAcceleration_,
                                                     wallPressure_);
            ThreadTeam& team = ThreadTeam::shared();
            const auto pressures = [&](int t, int begin, int end) {
                updateFluidPressureOver(pa_, prm_.eos, begin, end);
                team.barrier();
                walls.extrapolate(t, ThreadTeam::threadsOfRun());
                team.barrier();
                if (t == 0) walls.balance(ThreadTeam::threadsOfRun());
                walls.store(begin, end);
            };
            auto pass = [&](auto withViscosity, auto withGradient) {
                constexpr bool V = decltype(withViscosity)::value;
                constexpr bool G = decltype(withGradient)::value;
                return ec ? computeAcceleration<K, MomentumForm::EnergyConserving, V, G>(
                                pa_, stencil_, k, prm_, f.momentum, ax_, az_, wallContacts_,
                                releaseVx, releaseVz, gx, gz, pressures)
                          : computeAcceleration<K, MomentumForm::Monaghan, V, G>(
                                pa_, stencil_, k, prm_, f.momentum, ax_, az_, wallContacts_,
                                releaseVx, releaseVz, gx, gz, pressures);
            };
            maxAcc_ = viscous ? (gradient ? pass(std::true_type{}, std::true_type{})
                                          : pass(std::true_type{}, std::false_type{}))
                              : (gradient ? pass(std::false_type{}, std::true_type{})
                                          : pass(std::false_type{}, std::false_type{}));
        },
        kernel_);
}

void Simulation::densityRate(OwnLoop before, OwnLoop after) {
    if (settings_.scheme.singlePrecision)
        densityPass(singleFactors_, before, after);
    else
        densityPass(doubleFactors_, before, after);
}

template <class S> void Simulation::densityPass(PassFactors<S>& f, OwnLoop before, OwnLoop after) {
    const bool diffusion = diffusion_ != DiffusionTerm::None;
    // The two passes' per-particle factors are never needed at once: this pass borrows
    // the momentum pass's storage (16 bytes per particle less in double precision; in
    // single also the copies and sums), each refills it first.
    auto borrow = [&] {
        f.density.diffusionWeight.swap(f.momentum.volume);
        f.density.rhoOverC2.swap(f.momentum.pOverRho2);
        f.density.vx.swap(f.momentum.vx), f.density.vz.swap(f.momentum.vz);
        f.density.rho.swap(f.momentum.rho), f.density.m.swap(f.momentum.m);
        f.density.sum.swap(f.momentum.sumX);
    };
    borrow();
    if (diffusion)
        f.density.prepare(pa_, prm_.eos,
                          diffusion_ == DiffusionTerm::MolteniColagrossi); // (by the pass)
    std::visit(
        [&](const auto& k) {
            using K = std::decay_t<decltype(k)>;
            switch (diffusion_) {
            case DiffusionTerm::None:
                computeDensityRate<K, DiffusionTerm::None>(pa_, stencil_, k, prm_, f.density, D_,
                                                           before, after);
                break;
            case DiffusionTerm::DeltaSPH: // gradients from the momentum pass before it
                computeDensityRate<K, DiffusionTerm::DeltaSPH>(pa_, stencil_, k, prm_, f.density,
                                                               D_, before, after);
                break;
            case DiffusionTerm::MolteniColagrossi:
                computeDensityRate<K, DiffusionTerm::MolteniColagrossi>(
                    pa_, stencil_, k, prm_, f.density, D_, before, after);
                break;
            }
        },
        kernel_);
    borrow(); // (swapped back)
}

void Simulation::setPaddle(std::shared_ptr<const PaddleMotion> motion, const Particles* reference,
                           double referenceTime, std::unique_ptr<ActiveAbsorption> absorber,
                           std::unique_ptr<VolumeCompensation> compensation) {
    paddle_ = std::move(motion);
    absorber_ = paddle_ ? std::move(absorber) : nullptr;
    compensation_ = paddle_ ? std::move(compensation) : nullptr;
    const double X = paddleDisplacement(time_);
    std::unordered_map<std::int64_t, double> referenceRest;
    if (reference && paddle_) {
        const double X0 = paddle_->displacement(referenceTime); // no correction yet then
        for (std::size_t j = 0; j < reference->size(); ++j)
            if (reference->type[j] == int(ParticleType::Paddle))
                referenceRest[reference->id[j]] = reference->x[j] - X0;
    }
    faceRest_ = -1e300;
    paddleRestById_.clear();
    for (std::size_t i = 0; i < pa_.size() && paddle_; ++i)
        if (pa_.type[i] == int(ParticleType::Paddle)) {
            const auto it = referenceRest.find(pa_.id[i]);
            const double rest = it != referenceRest.end() ? it->second : pa_.x[i] - X;
            paddleRestById_[pa_.id[i]] = rest;
            faceRest_ = std::max(faceRest_, rest);
        }
    paddleAcceleration_ = 0;
    indexPaddle();
    if (paddle_) movePaddle(time_);
    dropSummary();
}

void Simulation::indexPaddle() {
    paddleIndex_.clear();
    paddleRestX_.clear();
    for (std::size_t i = 0; i < pa_.size(); ++i)
        if (pa_.type[i] == int(ParticleType::Paddle)) {
            paddleIndex_.push_back(int(i));
            if (paddle_) paddleRestX_.push_back(paddleRestById_.at(pa_.id[i]));
        }
}

double Simulation::paddleDisplacement(double t) const {
    if (!paddle_) return 0;
    return paddle_->displacement(t) + absorptionDisplacement(t) + compensationDisplacement(t);
}

double Simulation::paddleVelocity(double t) const {
    return paddle_->velocity(t) + (absorber_ ? absorber_->velocity() : 0.0) +
           (compensation_ ? compensation_->velocity() : 0.0);
}

std::string Simulation::wavemakerStateEntries() const {
    std::string s;
    if (absorber_) s += "activeAbsorption\n{\n" + absorber_->stateEntries() + "}\n";
    if (compensation_) s += "volumeCompensation\n{\n" + compensation_->stateEntries() + "}\n";
    return s;
}

// Paddle particles at X(t), moving with U(t); their acceleration enters the wall pressure.
void Simulation::movePaddle(double t) {
    if (!paddle_) return;
    const double X = paddleDisplacement(t), U = paddleVelocity(t),
                 A = paddle_->acceleration(t) + (absorber_ ? absorber_->acceleration() : 0.0) +
                     (compensation_ ? compensation_->acceleration() : 0.0);
    for (std::size_t k = 0; k < paddleIndex_.size(); ++k) {
        pa_.x[paddleIndex_[k]] = paddleRestX_[k] + X;
        pa_.vx[paddleIndex_[k]] = U;
    }
    paddleAcceleration_ = A;
}

void Simulation::step(double dt) {
    movePaddle(time_);
    switch (settings_.scheme.integrator) { // (each one first refreshes the stencil: interact())
    case IntegratorKind::SymplecticEuler:
        symplecticEuler(dt);
        break;
    case IntegratorKind::PredictorCorrector:
        predictorCorrector(dt);
        break;
    case IntegratorKind::Verlet:
        verlet(dt);
        break;
    }
    time_ += dt;
    if (compensation_) compensation_->advance(time_);
    if (absorber_) // the level the step has made, in front of the paddle where it now is
        absorber_->update(pa_, time_, faceRest_ + paddleDisplacement(time_), *paddle_);
    movePaddle(time_);
    if (damping_.active()) damping_.apply(pa_, dt);
    if (movesAfterIntegrator()) dropSummary(); // (an integrator's summary: made before these)
    summary(); // (what the time loop asks next, in one loop: StateSummary)
}

bool Simulation::movesAfterIntegrator() const {
    return paddle_ || damping_.active();
}

double Simulation::paddleMove2() const {
    double largestMove2 = 0;
    for (const int i : paddleIndex_) {
        const double dx = pa_.x[std::size_t(i)] - xBuild_[std::size_t(i)],
                     dz = pa_.z[std::size_t(i)] - zBuild_[std::size_t(i)];
        largestMove2 = std::max(largestMove2, dx * dx + dz * dz);
    }
    return largestMove2;
}

// The paper's order: F^n -> v^{n+1} -> D with v^{n+1} -> rho^{n+1} -> r^{n+1}.
// Positions do not move between the two passes, so one cell stencil serves both.
// The velocities' update, and then the densities' and positions' (with the step's summary,
// where nothing moves the particles after them in step()), in the density pass's run of the
// team, each thread over its particles: two runs a step fewer (dam break dx 0.02, 2 threads:
// see bench/README.md).
void Simulation::symplecticEuler(double dt) {
    interact(false);
    if (paddle_) { // the paddle's v^{n+1}, at its positions r^n like everything else (the
                   // update below moves the fluid's alone)
        const double U = paddleVelocity(time_ + dt);
        for (int i : paddleIndex_)
            pa_.vx[std::size_t(i)] = U;
    }
    // (through restrict pointers: the compiler may not otherwise assume the arrays apart,
    // and reloads them each iteration)
    const int* __restrict type = pa_.type.data();
    double* __restrict vx = pa_.vx.data(), * __restrict vz = pa_.vz.data();
    double* __restrict rho = pa_.rho.data(), * __restrict x = pa_.x.data(), * __restrict z = pa_.z.data();
    const double* __restrict ax = ax_.data(), * __restrict az = az_.data();
    const double* __restrict D = D_.data();
    const bool summaryHere = !movesAfterIntegrator();
    struct alignas(64) Part { // per thread (a cache line each at least)
        StateSummary summary;
    };
    std::vector<Part> parts(std::size_t(ThreadTeam::maxThreads()));
    const auto velocities = [=](int, int begin, int end) {
        updateVelocities(begin, end, dt, type, ax, az, vx, vz);
    };
    const auto positions = [&](int t, int begin, int end) {
        advanceDensityAndPosition(begin, end, dt, type, D, vx, vz, rho, x, z);
        if (summaryHere) parts[std::size_t(t)].summary = summaryOver(begin, end);
    };
    densityRate(velocities, positions);
    if (!summaryHere) return;
    StateSummary all = parts[0].summary;           // (the threads' parts in thread order; those of
    for (std::size_t t = 1; t < parts.size(); ++t) // threads the run had not, empty)
        all = all.with(parts[t].summary);
    keepSummary(all);
}

// (functions of their own: their restrict parameters tell the compiler the arrays apart,
// and it vectorises the loops; through a closure's pointers it took the loop as it was, too
// many arrays to check for overlap at run time)
void Simulation::updateVelocities(int begin, int end, double dt, const int* __restrict type,
                                  const double* __restrict ax, const double* __restrict az,
                                  double* __restrict vx, double* __restrict vz) {
    for (int i = begin; i < end; ++i) {
        const double fluid = type[i] == 0 ? dt : 0.0;
        vx[i] += fluid * ax[i];
        vz[i] += fluid * az[i];
    }
}

void Simulation::advanceDensityAndPosition(int begin, int end, double dt,
                                           const int* __restrict type, const double* __restrict D,
                                           const double* __restrict vx, const double* __restrict vz,
                                           double* __restrict rho, double* __restrict x,
                                           double* __restrict z) {
    for (int i = begin; i < end; ++i) {
        const double fluid = type[i] == 0 ? dt : 0.0;
        rho[i] += fluid * D[i];
        x[i] += fluid * vx[i];
        z[i] += fluid * vz[i];
    }
}

void Simulation::saveStartOfStep() {
    x0_ = pa_.x, z0_ = pa_.z, vx0_ = pa_.vx, vz0_ = pa_.vz, rho0_ = pa_.rho;
}

// Monaghan's predictor-corrector (midpoint): half step with rates at n, rates at the
// half step, half step again from n with those, then extrapolate X^{n+1} = 2 X^{n+1/2} - X^n.
void Simulation::predictorCorrector(double dt) {
    const int n = int(pa_.size());
    const double h = 0.5 * dt;
    interact(true);
    saveStartOfStep();
    forEachParticle(&stencil_, n, [&](int i) {
        if (pa_.type[i] != 0) return;
        pa_.x[i] += h * pa_.vx[i];
        pa_.z[i] += h * pa_.vz[i];
        pa_.vx[i] += h * ax_[i];
        pa_.vz[i] += h * az_[i];
        pa_.rho[i] += h * D_[i];
    });
    movePaddle(time_ + h);
    interact(true, true); // the wall contact released on v^n, as the first stage
    forEachParticle(&stencil_, n, [&](int i) {
        if (pa_.type[i] != 0) return;
        const double vxHalf = vx0_[i] + h * ax_[i], vzHalf = vz0_[i] + h * az_[i];
        const double rhoHalf = rho0_[i] + h * D_[i];
        const double xHalf = x0_[i] + h * vxHalf, zHalf = z0_[i] + h * vzHalf;
        pa_.vx[i] = 2 * vxHalf - vx0_[i];
        pa_.vz[i] = 2 * vzHalf - vz0_[i];
        pa_.rho[i] = 2 * rhoHalf - rho0_[i];
        pa_.x[i] = 2 * xHalf - x0_[i];
        pa_.z[i] = 2 * zHalf - z0_[i];
    });
}

// DualSPHysics-style Verlet: X^{n+1} = X^{n-1} + 2 dt rate^n for v and rho,
// r^{n+1} = r^n + dt v^n + dt^2/2 a^n; a plain Euler step every 40 to decouple the
// odd and even sequences.
void Simulation::verlet(double dt) {
    const int n = int(pa_.size());
    interact(true);
    const bool euler = verletCount_ % 40 == 0 || vx0_.size() != pa_.size();
    ++verletCount_;
    if (vx0_.size() != pa_.size()) saveStartOfStep();
    forEachParticle(&stencil_, n, [&](int i) {
        if (pa_.type[i] != 0) return;
        const double vx = pa_.vx[i], vz = pa_.vz[i], rho = pa_.rho[i];
        pa_.x[i] += dt * vx + 0.5 * dt * dt * ax_[i];
        pa_.z[i] += dt * vz + 0.5 * dt * dt * az_[i];
        if (euler) {
            pa_.vx[i] = vx + dt * ax_[i];
            pa_.vz[i] = vz + dt * az_[i];
            pa_.rho[i] = rho + dt * D_[i];
        } else {
            pa_.vx[i] = vx0_[i] + 2 * dt * ax_[i];
            pa_.vz[i] = vz0_[i] + 2 * dt * az_[i];
            pa_.rho[i] = rho0_[i] + 2 * dt * D_[i];
        }
        vx0_[i] = vx, vz0_[i] = vz, rho0_[i] = rho;
    });
}

double Simulation::maxSpeed() const {
    const double v2 = reduceOverParticles(
        &stencil_, int(pa_.size()), 0.0,
        [&](int i) {
            return pa_.type[i] == 0 ? pa_.vx[i] * pa_.vx[i] + pa_.vz[i] * pa_.vz[i] : 0.0;
        },
        largest);
    return std::sqrt(v2);
}

double Simulation::stableTimeStep() const {
    const StateSummary& most = summary(); // (the fluid's largest density and speed)
    const double h = settings_.scheme.h;
    const double cMax = settings_.eos.soundSpeed(most.maxRho);
    const double dtAcoustic = settings_.courant * h / (cMax + std::sqrt(most.maxV2));
    const double dtForce = maxAcc_ > 0 ? settings_.forceFactor * std::sqrt(h / maxAcc_) : 1e300;
    return std::min({dtAcoustic, dtForce, diffusionTimeStep()});
}

double Simulation::diffusionTimeStep() const {
    const double delta = settings_.scheme.delta;
    return delta > 0 ? settings_.diffusionFactor * settings_.scheme.h / (delta * settings_.eos.c0)
                     : 1e300;
}

EnergyBudget Simulation::energy() const {
    const Vec2 g = settings_.g;
    return reduceOverParticles(
        &stencil_, int(pa_.size()), EnergyBudget{0, 0, 0},
        [&](int i) {
            if (pa_.type[i] != 0) return EnergyBudget{0, 0, 0};
            const double m = pa_.m[i];
            return EnergyBudget{0.5 * m * (pa_.vx[i] * pa_.vx[i] + pa_.vz[i] * pa_.vz[i]),
                                -m * (g.x * pa_.x[i] + g.z * pa_.z[i]),
                                m * settings_.eos.internalEnergy(pa_.rho[i])};
        },
        [](EnergyBudget a, EnergyBudget b) {
            return EnergyBudget{a.kinetic + b.kinetic, a.potential + b.potential,
                                a.internal + b.internal};
        });
}

} // namespace nami
