#pragma once
// CellStencil: the candidates of each particle's neighbourhood as at most five runs of
// consecutive particles in memory: the 5 x 5 cells around its cell, cells of half the
// search radius (a CellList of side cellSize(radius), particles in its cell order). Half
// cells: 5 x 5 of them cover (2.5 r)^2 against (3 r)^2 for 3 x 3 whole ones, 31 % fewer
// candidates. The interaction passes loop over
// these runs directly: contiguous loads the compiler turns into SIMD, no list to build or
// store (a neighbour list took ~120 bytes per particle and a sixth of the run time), at
// the price of visiting ~2.1 times as many candidates as there are neighbours (the kernel
// reads 0 beyond its support, so the extra candidates change no sum).
// The runs, and the order in which a pass visits them, are a function of the build
// positions and the order in memory alone, whatever the thread count.
#include "nami/core/Lanes.hpp"

#include <cstddef>
#include <vector>

namespace nami {

class CellList;

class CellStencil {
public:
    struct Runs {
        int count = 0;         // 1 to 5
        int first[5], last[5]; // [first[r], last[r]): particles in memory
    };
    static constexpr int reach = 2; // cells per search radius
    static double cellSize(double radius) { return radius / reach; }
    // Throws std::logic_error when the particles are not in cell order (memory sorted by
    // the cells of a CellList of side cellSize(radius) built from the same positions).
    void build(const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type, double radius);
    // The same from cells already built on these positions (of side cellSize(radius); the
    // particles since sorted into their order).
    void build(const CellList& cells, const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type);
    // The candidates of particle i (itself among them).
    const Runs& runs(std::size_t i) const { return cellRuns_[std::size_t(cellOf_[i])]; }
    // Whether any fluid particle is among them (a wall particle without one, far from the
    // water, has nothing to sum).
    bool fluidAmong(std::size_t i) const { return cellHasFluid_[std::size_t(cellOf_[i])] != 0; }
    std::size_t size() const { return cellOf_.size(); }
    // 1 for a fluid particle, 0 for a wall's, per particle: the loops' weight for the
    // terms between fluid particles only (no branch on the type per candidate).
    const double* fluidWeight() const { return fluid_.data(); }
    // Frees the memory; build() makes it again.
    void release() {
        std::vector<int>().swap(cellOf_);
        std::vector<Runs>().swap(cellRuns_);
        std::vector<char>().swap(cellHasFluid_);
        std::vector<double>().swap(fluid_);
    }

private:
    std::vector<int> cellOf_;
    std::vector<Runs> cellRuns_;
    std::vector<char> cellHasFluid_;
    std::vector<double> fluid_;
};

// Visits one particle's candidates in blocks of laneCount consecutive particles:
// body(b0, weight) with weight a Lanes: candidates b0 .. b0 + laneCount - 1, weight 1 in
// the lanes to take, 0 in the others (a run's last candidates are visited as the run's
// last full block, the part already visited weighted 0). With fewer than laneCount
// particles in all, body(b, 1.0): one candidate, weight a double. The body is a generic
// lambda; accumulate() adds its values to Lanes sums either way.
// (Always inlined: called as a function, its body's sums go through memory; GCC's
// heuristics left it out of line once the momentum pass grew by a few operations, and
// that pass took 50 % longer.)
template <class Body>
[[gnu::always_inline]] inline void forEachCandidateBlock(const CellStencil::Runs& runs, int n,
                                                         Body&& body) {
    for (int r = 0; r < runs.count; ++r) {
        const int j0 = runs.first[r], j1 = runs.last[r];
        if (n < laneCount) {
            for (int b = j0; b < j1; ++b)
                body(b, 1.0);
            continue;
        }
        int b0 = j0;
        for (; b0 + laneCount <= j1; b0 += laneCount)
            body(b0, splat<Lanes>(1));
        if (b0 == j1) continue;
        const int t0 = j1 - laneCount < 0 ? 0 : j1 - laneCount;
        const Lanes index = splat<Lanes>(t0) + laneIndex<Lanes>();
        body(t0, select(index >= splat<Lanes>(b0) && index < splat<Lanes>(j1), splat<Lanes>(1),
                        splat<Lanes>(0)));
    }
}
inline void accumulate(Lanes& sum, Lanes v) {
    sum += v;
}
inline void accumulate(Lanes& sum, double v) {
    sum[0] += v;
}
// The lane-by-lane minimum, the same way.
inline void keepSmallest(Lanes& smallest, Lanes v) {
    smallest = minLanes(smallest, v);
}
inline void keepSmallest(Lanes& smallest, double v) {
    smallest[0] = minLanes(smallest[0], v);
}

} // namespace nami
