#pragma once
// The interaction passes over each particle's cell stencil (CellStencil: at most five runs
// of consecutive particles), templated on the kernel, the momentum form and the optional
// terms, so that the inner loops have no virtual call, look-up or branch on settings per
// pair. The loops take consecutive candidates a vector register's worth at a time (Lanes:
// contiguous loads, one vector instruction for 4 or 8 pairs), each lane summing its own share, the
// lanes added in a fixed order at the end: the sums differ from a sequential loop's in round-off
// only, and do not depend on the thread count. A candidate beyond the kernel's support
// adds exactly 0 (W and its gradient vanish there), and so does the particle itself (its
// r_ab = 0, v_ab = 0, rho_b - rho_a = 0); terms between fluid particles only carry the
// stencil's fluid weight (1 or 0) instead of a branch.
#include "nami/core/ThreadTeam.hpp"
#include "nami/core/Vec2.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/physics/PairTerms.hpp"
#include "nami/physics/TaitEos.hpp"
#include "nami/solver/PassFactors.hpp"
#include "nami/solver/PassPrecision.hpp"
#include "nami/solver/Pressures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace nami {

// The wall-contact push (cx, cz) of fluid particle a, turned onto the wall's outward normal
// n = -grad sum_w W(r_aw) (the gradient of the wall particles' kernel sum, smooth along a
// wall: the kernel spans four of its particles) with its size kept, and only while the
// particle is not moving away from the wall (relative velocity (ux, uz) . n <= 0).
// The pairs' radial pushes alone would leave wells between neighbouring wall particles
// (0.2 dx deep) that hold a thin film on a gentle slope; turned onto the normal, a film
// slides as on the smooth frictionless wall the boundary stands for. Its size, not its
// component along n: at a convex tip a particle can come up beside the last wall particle,
// where that particle's push points along the wall or into it (the flare's overhang at
// dx 0.04: a particle rising under the tip, 0.23 dx from the tip's particle, had its push
// at 110 degrees to n; with the component, dropped as pointing inward, it got 0.52 dx into
// the overhang). Released as the particle leaves, the push only ever takes energy out
// (it is along n, the motion against n): where the normal turns, at a convex corner, a
// particle sliding past would otherwise be pushed along its own motion on the way out (the
// flare's overhang at dx 0.01: a film at 3.5 m/s shot off the tip at 6.7 m/s and went to
// 0.70 rho0, stopping the run).
template <class K>
inline void projectOnWallNormal(int a, const double* x, const double* z, const int* type,
                                const CellStencil& cells, const K& kernel, double ux, double uz,
                                double& cx, double& cz) {
    double nx = 0, nz = 0;
    const CellStencil::Runs& runs = cells.runs(std::size_t(a));
    for (int r = 0; r < runs.count; ++r)
        for (int b = runs.first[r]; b < runs.last[r]; ++b) {
            if (type[b] == 0) continue;
            const double dx = x[a] - x[b], dz = z[a] - z[b];
            const double F = kernel.gradFactor(std::sqrt(dx * dx + dz * dz)); // <= 0
            nx -= F * dx, nz -= F * dz;
        }
    const double n2 = nx * nx + nz * nz;
    const double size = n2 > 0 ? std::sqrt((cx * cx + cz * cz) / n2) : 0.0; // |c| / |n|
    const bool push = ux * nx + uz * nz <= 0;
    cx = push ? size * nx : 0.0;
    cz = push ? size * nz : 0.0;
}

// The renormalised density gradient of a fluid particle over its fluid neighbours
// (Antuono et al. 2010, the delta-SPH's):
//   <grad rho>_a = L_a sum_b (rho_b - rho_a) grad_a W_ab V_b,
//   L_a = [sum_b (r_b - r_a) (x) grad_a W_ab V_b]^-1,
// exact for any linear field whatever the neighbours' arrangement (a free surface, a wall,
// where the fluid stencil is one-sided), so the diffusion built on it leaves the
// hydrostatic field alone with no correction. Where the matrix is singular or nearly so
// (a particle with fewer than a line of neighbours: splash), the gradient is taken as 0.
// Summed in the momentum pass (computeAcceleration), which visits the same pairs.
struct DensityGradientSums {
    // B = -sum F V r_ab r_ab^T (symmetric, positive: F <= 0), s = sum (rho_b - rho_a) F V r_ab,
    // with r_ab = (dx, dz), F V = F V_b (0 for a wall particle); summed in the pass's loop.
    double bxx = 0, bxz = 0, bzz = 0, sx = 0, sz = 0;
    void solve(double& gx, double& gz) const {
        // A full support gives B = I; 0.01 of that is a particle with no neighbours across
        // one direction.
        const double det = bxx * bzz - bxz * bxz;
        if (det < 0.01) {
            gx = gz = 0;
            return;
        }
        gx = (bzz * sx - bxz * sz) / det;
        gz = (bxx * sz - bxz * sx) / det;
    }
};

// Whether some fluid particle other than a lies within sqrt(radius2) of it. In the water
// that is one of the particles next to it in memory (its own cell's), looked at first.
inline bool hasFluidNeighbour(int a, const CellStencil::Runs& runs, int n, const double* x,
                              const double* z, const double* fluid, double radius2) {
    auto near = [&](int b) {
        const double dx = x[a] - x[b], dz = z[a] - z[b];
        return b != a && fluid[b] > 0 && dx * dx + dz * dz < radius2;
    };
    for (int k = 1; k <= 8; ++k)
        if ((a + k < n && near(a + k)) || (a - k >= 0 && near(a - k))) return true;
    for (int r = 0; r < runs.count; ++r)
        for (int b = runs.first[r]; b < runs.last[r]; ++b)
            if (near(b)) return true;
    return false;
}

// Acceleration of fluid particles (momentum equation + gravity, + wall contact); returns
// max |a|. 'contacts' counts the fluid particles that felt the wall-contact term.
// (releaseVx, releaseVz): the velocities that decide the contact's release, the current
// ones unless given. A two-stage integrator passes its start-of-step velocities at the
// second stage: judged on the predicted velocity, a push strong enough to turn the
// particle within the half step released itself there, so the step that counts never
// carried it (the predictor-corrector's wave flume at dx 0.04: bed particles at the
// paddle's foot slipped under the bed's first layer and reached 1.9 m/s by 8 s, against
// 0.3 m/s in the flow; with the symplectic integrator it stayed at 0.3; test:
// HardCases.StandardSchemeAtThePaddleKeepsToTheWaves).
// With (gradRhoX, gradRhoZ) given, the same loop also sums each fluid particle's
// renormalised density gradient (DensityGradientSums above) for the delta-SPH diffusion of the
// density pass that follows at the same positions and densities: no pass of its own.
// Each pair is visited once, from its lower index (CellStencil.hpp: forEachLaterCandidateBlock,
// forEachInBands): the pair's force acts on both particles, equal and opposite in the paper's form
// (m_a a_a = -m_b a_b), and is summed for a in registers and for b in ax, az; a wall particle
// visits its later fluid neighbours for their share, its own sums are dropped.
// S, the precision of the pass's arithmetic, from the factors (ParticleFactorsOf<S>).
// before(t, begin, end): the caller's loop over each thread's particles in the pass's run of
// the team, ahead of its first loop (which reads their p and rho: the pressures' update).
template <class K, MomentumForm M, bool Viscous, bool Gradient = false, class S = double>
double computeAcceleration(const Particles& pa, const CellStencil& cells, const K& kernel,
                           const InteractionParams& prm, ParticleFactorsOf<S>& f,
                           std::vector<double>& ax, std::vector<double>& az, long& contacts,
                           const std::vector<double>* releaseVx = nullptr,
                           const std::vector<double>* releaseVz = nullptr,
                           std::vector<S>* gradRhoX = nullptr, std::vector<S>* gradRhoZ = nullptr,
                           OwnLoop before = {}) {
    using V = LanesOf<S>;
    constexpr bool single = std::is_same_v<S, float>;
    const int n = int(pa.size());
    const std::size_t size = pa.size();
    const double* __restrict x = pa.x.data(), * __restrict z = pa.z.data();
    const double* __restrict vx = pa.vx.data(), * __restrict vz = pa.vz.data();
    const double* uRelease = releaseVx ? releaseVx->data() : vx;
    const double* wRelease = releaseVz ? releaseVz->data() : vz;
    const double* __restrict p = pa.p.data(), * __restrict rho = pa.rho.data();
    const StateInPrecision<S> state(pa, prm.eos, f);
    const S* __restrict vxS = state.vx, * __restrict vzS = state.vz;
    const S* __restrict mS = state.m, * __restrict rhoS = state.rho;
    const S* __restrict volume = f.volume.data();
    const S* __restrict pOverRho2 = f.pOverRho2.data();
    const S* __restrict c = f.soundSpeed.data();
    const int* __restrict type = pa.type.data();
    const double* __restrict fluidD = cells.fluidWeight();
    const S* __restrict fluid = cells.fluidWeightAs<S>();
    const std::uint8_t* __restrict fluidFlags = cells.fluidFlags();
    constexpr bool ec = M == MomentumForm::EnergyConserving;
    const S h = S(kernel.h), alpha = S(prm.alpha), beta = S(prm.beta), rhoRefS = S(state.rhoRef);
    const double r0 = prm.contactRadius, r02 = r0 * r0, strength = prm.contactStrength;
    const double dampingRate = r0 > 0 ? 2 * std::sqrt(2 * strength / r0) : 0; // 2 sqrt2 c0/r0
    const double radius2 = kernel.radius() * kernel.radius();
    const double scale = kernel.gradShapeScale();
    constexpr S farAway = single ? S(1e30) : S(1e300); // [m^2]
    f.pairPressure.resize(size), f.nearestWall.resize(size);
    if constexpr (Gradient)
        for (std::vector<S>& sums : f.gradientSums)
            sums.resize(size);
    S* __restrict pairP = f.pairPressure.data();
    S* __restrict nearest = f.nearestWall.data();   // the smallest r^2 to a wall particle
    S* __restrict sx = sumsInPrecision(ax, f.sumX); // (sums of the kernel gradient's shape times
    S* __restrict sz = sumsInPrecision(az, f.sumZ); // the pair's term: scaled once at the end)
    double* accX = ax.data();                       // (the same array as sx in double precision)
    double* accZ = az.data();
    S* __restrict gb[5] = {};
    if constexpr (Gradient) {
        for (int k = 0; k < 5; ++k)
            gb[k] = f.gradientSums[k].data();
    }

    // The pressure each particle brings to its pairs: p in the paper's form, p / rho^2 in
    // Monaghan's (1992); 0 for a drop. A particle with no fluid particle within its kernel
    // is a drop in the air, at the air's pressure: the tension its density may still carry
    // (a drop keeps the density it left the water with: computeDensityRate) has nothing to
    // pull on. Left in, it held such a drop to a wall: one at 0.83 rho0 (-53 kPa) slid
    // along the vertical seawall's crest at dx 0.04, within its first layer, and was drawn
    // 1.2 dx into the wall at its edge. (Its pairs with fluid particles lie beyond the
    // kernel.)
    auto prologue = [=, &cells](int a) {
        const bool drop =
            type[a] == 0 && p[a] < 0 &&
            !hasFluidNeighbour(a, cells.runs(std::size_t(a)), n, x, z, fluidD, radius2);
        pairP[a] = drop ? S(0) : ec ? S(p[a]) : pOverRho2[a];
        sx[a] = sz[a] = 0, nearest[a] = farAway;
        if constexpr (Gradient)
            for (int k = 0; k < 5; ++k)
                gb[k][a] = 0;
        state.fill(a);
    };
    const auto filler = f.filler(pa);
    const bool fillFactors = f.pending != nullptr;
    f.pending = nullptr;
    auto firstLoop = [&](int t, int begin, int end) {
        before(t, begin, end);
        fillFactorsThen<!single>(begin, end, fillFactors, filler, prologue);
    };

    // The last loop over the particles: the accelerations from the sums, and the largest.
    S* gx = Gradient ? gradRhoX->data() : nullptr;
    S* gz = Gradient ? gradRhoZ->data() : nullptr;
    struct alignas(64) Found { // per thread (a cache line each)
        double maxA2 = 0;
        long touched = 0;
    };
    std::vector<Found> found(std::size_t(ThreadTeam::maxThreads()));
    auto lastLoop = [&](int t, int begin, int end) {
        double maxA2 = 0;
        long touched = 0;
        for (int a = begin; a < end; ++a) {
            if (type[a] != 0) {
                accX[a] = accZ[a] = 0;
                if constexpr (Gradient)
                    gx[a] = gz[a] = 0; // read (with weight 0) by the density pass
                continue;
            }
            if constexpr (Gradient) {
                DensityGradientSums grad;
                grad.bxx = scale * gb[0][a], grad.bxz = scale * gb[1][a],
                grad.bzz = scale * gb[2][a];
                grad.sx = scale * gb[3][a], grad.sz = scale * gb[4][a];
                double gxa, gza;
                grad.solve(gxa, gza);
                gx[a] = S(gxa), gz[a] = S(gza);
            }
            double cx = 0, cz = 0;
            if (nearest[a] < r02) { // rare: only where a wall would leak
                const double xa = x[a], za = z[a], vxa = vx[a], vza = vz[a];
                const CellStencil::Runs& runs = cells.runs(std::size_t(a));
                double wallVx = 0,
                       wallVz = 0; // summed velocities of the wall particles in contact
                int inContact = 0;
                for (int r = 0; r < runs.count; ++r)
                    for (int b = runs.first[r]; b < runs.last[r]; ++b) {
                        const double dx = xa - x[b], dz = za - z[b];
                        const double r2 = dx * dx + dz * dz;
                        if (!(r2 < r02 && type[b] != 0)) continue;
                        const double vDotR = (vxa - vx[b]) * dx + (vza - vz[b]) * dz;
                        const double s = wallContactFactor(r2, r0, strength) -
                                         wallContactDamping(r2, r0, dampingRate) * vDotR / r2;
                        cx += s * dx;
                        cz += s * dz;
                        wallVx += uRelease[b], wallVz += wRelease[b], ++inContact;
                    }
                if (cx != 0 || cz != 0) { // rare: a few particles a step
                    ++touched;
                    projectOnWallNormal(a, x, z, type, cells, kernel,
                                        uRelease[a] - wallVx / inContact,
                                        wRelease[a] - wallVz / inContact, cx, cz);
                }
            }
            const double sumScale = ec ? scale / rho[a] : scale;
            accX[a] = -sumScale * double(sx[a]) + cx + prm.g.x; // (in double: sx is accX)
            accZ[a] = -sumScale * double(sz[a]) + cz + prm.g.z;
            maxA2 = std::max(maxA2, accX[a] * accX[a] + accZ[a] * accZ[a]);
        }
        found[std::size_t(t)] = Found{maxA2, touched};
    };

    forEachInBands(
        cells, [ =, &cells, &kernel ](int a) __attribute__((always_inline)) {
            const bool aFluid = type[a] == 0;
            if (!aFluid && !cells.fluidAmong(std::size_t(a))) return;
            const Broadcast<double> xa = x[a], za = z[a];
            const Broadcast<S> vxa = vxS[a], vza = vzS[a], rhoA = rhoS[a];
            const Broadcast<S> pA = pairP[a], mA = mS[a], volumeA = volume[a];
            const S fluidA = aFluid ? 1 : 0;
            const Broadcast<S> fluidVolumeA = fluidA * volumeA.value;
            const Broadcast<S> cA = Viscous ? c[a] : 0;
            V sxA{}, szA{}, bxx{}, bxz{}, bzz{}, gsx{}, gsz{};
            V nearestA = splat<V>(farAway);
            // The smallest r^2 to a wall particle, for the wall contact, is tracked only where
            // the stencil holds one: elsewhere (most of the water) no pair could change it,
            // neither a's own nor a wall particle's visit (a's stencil would then hold it).
            // A wall particle skips the blocks of wall candidates: their pairs' terms go to
            // wall particles' sums, which are dropped.
            auto visitPairs = [&](auto nearWall, auto wallA) __attribute__((always_inline)) {
                constexpr bool trackWalls = decltype(nearWall)::value;
                constexpr bool fromWall = decltype(wallA)::value;
                auto pair = [ =, &sxA, &szA, &bxx, &bxz, &bzz, &gsx, &gsz, &
                              nearestA ](int b0, auto weight) __attribute__((always_inline)) {
                    using T = decltype(weight);
                    const T dx = differenceLanes<T>(xa, x + b0),
                            dz = differenceLanes<T>(za, z + b0);
                    const T r2 = dx * dx + dz * dz;
                    const T F = kernel.gradShape(sqrtLanes(r2)) * weight;
                    const T fluidB = loadLanes<T>(fluid + b0);
                    // The pair's term for a (qA) and for b (qB), m P_ab with P_ab the pressure
                    // term, (p_a + p_b) / (rho_a rho_b) in the paper's form (each particle's
                    // 1 / rho applied to its sums at the end) or p_a / rho_a^2 + p_b / rho_b^2
                    // in Monaghan's, plus Pi_ab, the artificial viscosity (fluid pairs only).
                    const T P = as<T>(pA) + loadLanes<T>(pairP + b0);
                    T qA, qB;
                    if constexpr (ec)
                        qA = P * loadLanes<T>(volume + b0), qB = P * as<T>(volumeA);
                    else
                        qA = P * loadLanes<T>(mS + b0), qB = P * as<T>(mA);
                    if constexpr (Viscous) {
                        const T vDotR = (as<T>(vxa) - loadLanes<T>(vxS + b0)) * dx +
                                        (as<T>(vza) - loadLanes<T>(vzS + b0)) * dz;
                        const T rhoB = loadLanes<T>(rhoS + b0), mB = loadLanes<T>(mS + b0);
                        const T Pi = (fluidA * fluidB) *
                                     artificialViscosity(
                                         vDotR, r2, h, S(0.5) * (as<T>(cA) + loadLanes<T>(c + b0)),
                                         rhoRefS + S(0.5) * (as<T>(rhoA) + rhoB), alpha, beta);
                        if constexpr (ec)
                            qA += Pi * ((rhoRefS + as<T>(rhoA)) * mB),
                                qB += Pi * ((rhoRefS + rhoB) * as<T>(mA));
                        else
                            qA += Pi * mB, qB += Pi * as<T>(mA);
                    }
                    const T sA = qA * F, sB = qB * F;
                    accumulate(sxA, sA * dx);
                    accumulate(szA, sA * dz);
                    subtractFrom(sx + b0, sB * dx); // r_ba = -r_ab
                    subtractFrom(sz + b0, sB * dz);
                    // (fluid pairs only; b's sums as a's, with r_ba r_ba^T)
                    if constexpr (Gradient) {
                        const T FVB = F * fluidB * loadLanes<T>(volume + b0),
                                FVA = F * as<T>(fluidVolumeA);
                        const T dRho = loadLanes<T>(rhoS + b0) - as<T>(rhoA);
                        const T dxx = dx * dx, dxz = dx * dz, dzz = dz * dz;
                        accumulate(bxx, -FVB * dxx), accumulate(bxz, -FVB * dxz),
                            accumulate(bzz, -FVB * dzz);
                        accumulate(gsx, dRho * FVB * dx), accumulate(gsz, dRho * FVB * dz);
                        subtractFrom(gb[0] + b0, FVA * dxx), subtractFrom(gb[1] + b0, FVA * dxz);
                        subtractFrom(gb[2] + b0, FVA * dzz);
                        addTo(gb[3] + b0, dRho * FVA * dx), addTo(gb[4] + b0, dRho * FVA * dz);
                    }
                    if constexpr (fromWall)
                        keepSmallestAt(nearest + b0, select(weight > 0, r2, splat<T>(farAway)));
                    else if constexpr (trackWalls)
                        // (a fluid candidate, or one weighted 0, as far away)
                        keepSmallest(nearestA,
                                     select(weight > 0, r2 + fluidB * farAway, splat<T>(farAway)));
                };
                forEachLaterBlockOf<V, fromWall>(cells.runs(std::size_t(a)), a, n, fluidFlags,
                                                 pair);
            };
            if (!aFluid) {
                visitPairs(std::true_type{}, std::true_type{});
                return;
            }
            const bool nearWall = cells.wallAmong(std::size_t(a));
            if (nearWall)
                visitPairs(std::true_type{}, std::false_type{});
            else
                visitPairs(std::false_type{}, std::false_type{});
            sx[a] = S(sx[a] + sumLanes(sxA)), sz[a] = S(sz[a] + sumLanes(szA));
            if (nearWall) nearest[a] = minLanes(nearest[a], smallestLane(nearestA));
            if constexpr (Gradient) {
                S* const sums[5] = {gb[0] + a, gb[1] + a, gb[2] + a, gb[3] + a, gb[4] + a};
                const V lanes[5] = {bxx, bxz, bzz, gsx, gsz};
                for (int k = 0; k < 5; ++k)
                    *sums[k] = S(*sums[k] + sumLanes(lanes[k]));
            }
        },
        firstLoop, lastLoop);

    double maxA2 = 0;
    long touched = 0;
    for (const Found& part : found)
        maxA2 = std::max(maxA2, part.maxA2), touched += part.touched;
    contacts += touched;
    return std::sqrt(maxA2);
}

// Density rate of fluid particles, with the velocities currently in 'pa':
//   D_a = sum_b m_b (v_a - v_b) . grad_a W_ab  (+ density diffusion, fluid pairs);
// 0 for a particle with no fluid neighbour (a drop in the air).
// The hydrostatic density difference removed from the diffusion is the local one,
//   rho^H_b - rho^H_a = g (z_a - z_b) (rho/c^2)_mean,
// exact to first order at any depth and antisymmetric in a, b (mass is conserved).
// Each diffusion term is a separate instantiation, so the pure scheme's loop carries none
// of it. Each pair is visited once, as in computeAcceleration: b's share summed in D.
// before(begin, end) and after(t, begin, end): the caller's own loops over each thread's
// particles in the pass's run of the team (forEachInBands), before its first loop (what the
// rates are taken with: the velocities) and after its last (what is done with them).
enum class DiffusionTerm { None, MolteniColagrossi, DeltaSPH };
template <class K, DiffusionTerm Diffusion, class S = double>
void computeDensityRate(const Particles& pa, const CellStencil& cells, const K& kernel,
                        const InteractionParams& prm, DensityRateFactorsOf<S>& f,
                        std::vector<double>& D, OwnLoop before = {}, OwnLoop after = {}) {
    using V = LanesOf<S>;
    const int n = int(pa.size());
    const double* __restrict x = pa.x.data(), * __restrict z = pa.z.data();
    const StateInPrecision<S> state(pa, prm.eos, f);
    const S* __restrict vxS = state.vx, * __restrict vzS = state.vz;
    const S* __restrict mS = state.m, * __restrict rhoS = state.rho;
    const S* __restrict diffusionWeight = f.diffusionWeight.data();
    const S* __restrict rhoOverC2 = f.rhoOverC2.data();
    const S* __restrict gx = f.gradRhoX.data();
    const S* __restrict gz = f.gradRhoZ.data();
    const int* __restrict type = pa.type.data();
    const std::uint8_t* __restrict fluidFlags = cells.fluidFlags();
    const double h = kernel.h;
    const Broadcast<S> halfG = S(-0.5 * prm.g.z);
    const Broadcast<S> twoCoefficient = S(2 * prm.diffusion); // 2 delta h c0
    const Broadcast<S> coefficient = S(prm.diffusion);
    const Broadcast<S> eps2 = S(0.01 * h * h);
    const double radius2 = kernel.radius() * kernel.radius();
    constexpr bool diffusion = Diffusion != DiffusionTerm::None;
    // (the sums of the kernel gradient's shape times the pair's term, scaled at the end)
    S* __restrict sum = sumsInPrecision(D, f.sum);
    auto prologue = [=](int a) {
        sum[a] = 0;
        state.fill(a);
    };
    const auto filler = f.filler(pa);
    const bool fillFactors = f.pending != nullptr;
    f.pending = nullptr;
    auto firstLoop = [&](int t, int begin, int end) {
        before(t, begin, end);
        fillFactorsThen<std::is_same_v<S, double>>(begin, end, fillFactors, filler, prologue);
    };
    // The last loop: the rates from the sums.
    // A particle with no fluid particle within its kernel is a drop in the air: the sum,
    // over wall particles alone, says nothing of its volume (a drop hopping down a dry slope
    // drove it below 0.7 rho0), so it keeps the density it left with. (Asked here, not
    // counted in the pass: in the water the answer is the particle next to it in memory,
    // where the count cost a load and a store per block of candidates.)
    const double scale = kernel.gradShapeScale();
    double* rate = D.data(); // (the same array as sum in double precision)
    const double* __restrict fluidD = cells.fluidWeight();
    const auto rateOf = [=, &cells](int a) {
        rate[a] = type[a] == 0 &&
                          hasFluidNeighbour(a, cells.runs(std::size_t(a)), n, x, z, fluidD, radius2)
                      ? scale * double(sum[a])
                      : 0.0;
    };
    auto lastLoop = [&](int t, int begin, int end) {
        auto local = rateOf; // (in the thread's frame, as forEachParticle's)
        for (int a = begin; a < end; ++a)
            local(a);
        after(t, begin, end);
    };

    forEachInBands(
        cells, [ =, &cells, &kernel ](int a) __attribute__((always_inline)) {
            const bool aFluid = type[a] == 0;
            if (!aFluid && !cells.fluidAmong(std::size_t(a))) return;
            const Broadcast<double> xa = x[a], za = z[a];
            const Broadcast<S> vxa = vxS[a], vza = vzS[a], rhoA = rhoS[a], mA = mS[a];
            const Broadcast<S> weightA = diffusion ? diffusionWeight[a] : 0; // (0 for a wall)
            const Broadcast<S> rhoOverC2A =
                Diffusion == DiffusionTerm::MolteniColagrossi ? rhoOverC2[a] : 0;
            const Broadcast<S> gxA = Diffusion == DiffusionTerm::DeltaSPH ? gx[a] : 0;
            const Broadcast<S> gzA = Diffusion == DiffusionTerm::DeltaSPH ? gz[a] : 0;
            V sumA{};
            auto pair = [ =, &sumA ](int b0, auto weight) __attribute__((always_inline)) {
                using T = decltype(weight);
                const T dx = differenceLanes<T>(xa, x + b0), dz = differenceLanes<T>(za, z + b0);
                const T r2 = dx * dx + dz * dz;
                const T F = kernel.gradShape(sqrtLanes(r2)) * weight;
                // (v_a - v_b) . r_ab, the same for b: both differences change sign
                const T vDotR = (as<T>(vxa) - loadLanes<T>(vxS + b0)) * dx +
                                (as<T>(vza) - loadLanes<T>(vzS + b0)) * dz;
                T termA = loadLanes<T>(mS + b0) * vDotR, termB = as<T>(mA) * vDotR;
                if constexpr (Diffusion == DiffusionTerm::MolteniColagrossi) {
                    // Molteni & Colagrossi (2009) with the hydrostatic part removed (Fourtakas
                    // et al. 2019), so a stratified column at rest is left alone:
                    //   2 delta h c0 (rho_b - rho_a - rhoHydroBA) r^2/(r^2 + 0.01 h^2) (-F) V_b
                    // (V_b = m_b/rho_b; the wall's weight 0 leaves walls out without a
                    // branch); for b the difference changes sign, F does not.
                    const T rhoHydroBA =
                        as<T>(halfG) * dz * (as<T>(rhoOverC2A) + loadLanes<T>(rhoOverC2 + b0));
                    const T d = as<T>(twoCoefficient) *
                                (loadLanes<T>(rhoS + b0) - as<T>(rhoA) - rhoHydroBA) * r2 /
                                (r2 + as<T>(eps2));
                    termA -= d * loadLanes<T>(diffusionWeight + b0), termB += d * as<T>(weightA);
                } else if constexpr (Diffusion == DiffusionTerm::DeltaSPH) {
                    // Antuono et al. (2010): the difference less its linear part, from both
                    // particles' renormalised gradients, so only what no linear field
                    // explains (particle-scale noise) is diffused:
                    //   delta h c0 psi_ba r^2/(r^2 + 0.01 h^2) (-F) m_b/rho_b,
                    //   psi_ba = 2 (rho_b - rho_a) + (grad rho_a + grad rho_b) . r_ab
                    // (psi_ab = -psi_ba).
                    const T psi = 2 * (loadLanes<T>(rhoS + b0) - as<T>(rhoA)) +
                                  (as<T>(gxA) + loadLanes<T>(gx + b0)) * dx +
                                  (as<T>(gzA) + loadLanes<T>(gz + b0)) * dz;
                    const T d = as<T>(coefficient) * psi * r2 / (r2 + as<T>(eps2));
                    termA -= d * loadLanes<T>(diffusionWeight + b0), termB += d * as<T>(weightA);
                }
                accumulate(sumA, termA * F);
                addTo(sum + b0, termB * F);
            };
            // (a wall particle skips the blocks of wall candidates, as in computeAcceleration)
            const CellStencil::Runs& runs = cells.runs(std::size_t(a));
            if (!aFluid) {
                forEachLaterBlockOf<V, true>(runs, a, n, fluidFlags, pair);
                return;
            }
            forEachLaterBlockOf<V, false>(runs, a, n, fluidFlags, pair);
            sum[a] = S(sum[a] + sumLanes(sumA));
        },
        firstLoop, lastLoop);
}

} // namespace nami
