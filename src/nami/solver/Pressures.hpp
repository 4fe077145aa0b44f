#pragma once
// The pressures a momentum pass takes: the fluid's from the equation of state, the walls'
// (dummy particles') extrapolated from the fluid around them.
#include "nami/core/Lanes.hpp"
#include "nami/core/ThreadTeam.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/solver/InteractionParams.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace nami {

// Fluid pressures from the equation of state, of the particles [begin, end).
inline void updateFluidPressureOver(Particles& pa, const TaitEos& eos, int begin, int end) {
    const int* __restrict type = pa.type.data();
    const double* __restrict rho = pa.rho.data();
    double* __restrict p = pa.p.data();
    for (int i = begin; i < end; ++i)
        if (type[i] == 0) p[i] = eos.pressure(rho[i]);
}
// The same for all, each thread over its particleRange of 'cells'.
inline void updateFluidPressure(Particles& pa, const TaitEos& eos,
                                const CellStencil* cells = nullptr) {
    ThreadTeam::shared().run([&](int t, int threads) {
        const auto [begin, end] = particleRange(cells, int(pa.size()), t, threads);
        updateFluidPressureOver(pa, eos, begin, end);
    });
}

// Wall (dummy) particle pressure extrapolated from the fluid (Adami, Hu & Adams 2012):
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,
// clamped at 0 so walls never pull fluid; the density follows from the equation of state.
// a_w: the paddle's acceleration (horizontal) for its particles, 0 for the fixed walls.
// In two halves for a team's threads: extrapolate(), each thread over its share of the
// walls (CellStencil::wallShare), into 'scratch' once every fluid pressure is known; store()
// those of the particles [begin, end) into p and rho once every thread's extrapolate() is
// done (the loops read the walls' p and rho too, weighted 0, so none is written while they
// run): a thread's own particles, whose factors it fills next, with no wait between.
template <class K> class WallPressureExtrapolation {
public:
    WallPressureExtrapolation(Particles& pa, const CellStencil& cells, const K& kernel,
                              const InteractionParams& prm, double paddleAcceleration,
                              std::vector<double>& scratch)
        : pa_(pa), cells_(cells), kernel_(kernel), prm_(prm),
          paddleAcceleration_(paddleAcceleration) {
        scratch.resize(pa.size());
        newP_ = scratch.data();
        cells.wallBalance().prepare(ThreadTeam::maxThreads());
    }
    void extrapolate(int t, int threads) const {
        const int n = int(pa_.size());
        double* __restrict newP = newP_;
        const double* __restrict x = pa_.x.data(), * __restrict z = pa_.z.data();
        const double* __restrict p = pa_.p.data(), * __restrict rho = pa_.rho.data();
        const int* __restrict type = pa_.type.data();
        const double* __restrict fluid = cells_.fluidWeight();
        const std::uint8_t* __restrict fluidFlags = cells_.fluidFlags();
        const K kernel = kernel_;
        const double gx0 = prm_.g.x, gz = prm_.g.z, paddleA = paddleAcceleration_;
        const CellStencil& cells = cells_;
        // (pointers and the kernel as locals of this frame, as the loop's closure held them by
        // value before it became this class: loads the compiler can keep in registers)
        const CellStencil::WallShare share = cells.wallShare(t, threads);
        const auto started = std::chrono::steady_clock::now();
        for (int k = share.first; k < share.end; ++k) {
            const int a = cells.walls()[std::size_t(k)];
            if (!cells.fluidAmong(std::size_t(a))) { // dry: as with no fluid within the kernel
                newP[a] = 0;
                continue;
            }
            const Broadcast<double> xw = x[a], zw = z[a];
            Lanes sumW{}, sumP{}, sumRx{}, sumRz{};
            forEachCandidateBlock(cells.runs(std::size_t(a)), n, [&](int b0, auto weight) {
                using T = decltype(weight);
                if (noFluidAmong<lanesIn<T>>(fluidFlags + b0)) return; // (their terms all 0)
                const T dx = differenceLanes<T>(xw, x + b0), dz = differenceLanes<T>(zw, z + b0);
                const T rhoF = loadLanes<T>(rho + b0);
                const T W = kernel.W(sqrtLanes(dx * dx + dz * dz)) * weight *
                            loadLanes<T>(fluid + b0); // fluid neighbours only
                accumulate(sumW, W);
                accumulate(sumP, loadLanes<T>(p + b0) * W);
                accumulate(sumRx, rhoF * dx * W);
                accumulate(sumRz, rhoF * dz * W);
            });
            const double sW = sumLanes(sumW);
            double pw = 0;
            if (sW > 0) {
                const double aw = type[a] == int(ParticleType::Paddle) ? paddleA : 0.0;
                const double gx = gx0 - aw;
                pw = std::max(0.0,
                              (sumLanes(sumP) + gx * sumLanes(sumRx) + gz * sumLanes(sumRz)) / sW);
            }
            newP[a] = pw;
        }
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
        cells.wallBalance().record(t, cells.wetWalls(share), took.count());
    }
    // After every thread's extrapolate(), by one thread: the shares of the next.
    void balance(int threads) const { cells_.wallBalance().update(threads); }
    void store(int begin, int end) const {
        const std::vector<int>& walls = cells_.walls();
        const auto first = std::lower_bound(walls.begin(), walls.end(), begin);
        for (auto w = first; w != walls.end() && *w < end; ++w)
            pa_.p[std::size_t(*w)] = newP_[*w],
            pa_.rho[std::size_t(*w)] = prm_.eos.density(newP_[*w]);
    }

private:
    Particles& pa_;
    const CellStencil& cells_;
    const K& kernel_;
    const InteractionParams& prm_;
    double paddleAcceleration_;
    double* newP_;
};

// The wall pressures in a run of the team of their own. The solver runs the same halves in
// the momentum pass's run (Simulation::momentumPass).
template <class K>
void updateWallPressure(Particles& pa, const CellStencil& cells, const K& kernel,
                        const InteractionParams& prm, double paddleAcceleration,
                        std::vector<double>& scratch) {
    const WallPressureExtrapolation<K> walls(pa, cells, kernel, prm, paddleAcceleration, scratch);
    ThreadTeam& team = ThreadTeam::shared();
    team.run([&](int t, int threads) {
        walls.extrapolate(t, threads);
        team.barrier();
        if (t == 0) walls.balance(threads);
        const auto [begin, end] = particleRange(&cells, int(pa.size()), t, threads);
        walls.store(begin, end);
    });
}

} // namespace nami
