#include "nami/neighbours/CellStencil.hpp"

#include "nami/core/ThreadTeam.hpp"
#include "nami/neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace nami {

void CellStencil::build(const std::vector<double>& x, const std::vector<double>& z,
                        const std::vector<int>& type, double radius) {
    CellList cells;
    cells.build(x, z, cellSize(radius));
    build(cells, x, z, type);
}

void CellStencil::build(const CellList& cells, const std::vector<double>& x,
                        const std::vector<double>& z, const std::vector<int>& type) {
    const long n = long(x.size());
    cellRuns_.resize(std::size_t(cells.nx()) * std::size_t(cells.nz()));
    // (only the cells that hold particles: no other is looked up)
    const std::vector<int>& cellStart = cells.cellStart();
    auto holdsParticles = [&](int c) {
        return cellStart[std::size_t(c) + 1] > cellStart[std::size_t(c)];
    };
    forEachCellInShares(cells, [&](int c) {
        Runs& r = cellRuns_[std::size_t(c)];
        r.count = 0;
        if (!holdsParticles(c)) return;
        int ix, iz;
        cells.cellCoordsOf(c, ix, iz);
        r.count = std::int16_t(cells.stencilRuns(ix, iz, reach, r.first, r.last));
    });
    // Fluid particles before each place in memory, to tell the cells with fluid in reach.
    std::vector<int>& fluidBefore = countBefore_;
    fluidBefore.resize(std::size_t(n) + 1);
    fluidBefore[0] = 0;
    walls_.clear();
    for (long i = 0; i < n; ++i) {
        const bool fluid = type[std::size_t(i)] == 0;
        fluidBefore[std::size_t(i) + 1] = fluidBefore[std::size_t(i)] + fluid;
        if (!fluid) walls_.push_back(int(i));
    }
    cellHasFluid_.resize(cellRuns_.size()), cellHasWall_.resize(cellRuns_.size());
    forEachCellInShares(cells, [&](int c) {
        const Runs& r = cellRuns_[std::size_t(c)];
        int fluid = 0, all = 0;
        for (int k = 0; k < r.count; ++k) {
            fluid += fluidBefore[std::size_t(r.last[k])] - fluidBefore[std::size_t(r.first[k])];
            all += r.last[k] - r.first[k];
        }
        cellHasFluid_[std::size_t(c)] = fluid > 0;
        cellHasWall_[std::size_t(c)] = all > fluid;
    });
    cellOf_.resize(std::size_t(n)), fluid_.resize(std::size_t(n)),
        fluidSingle_.resize(std::size_t(n)), fluidFlag_.resize(std::size_t(n));
    threadLoop(n, [&](long i) {
        const std::size_t k = std::size_t(i);
        cellOf_[k] = cells.cellOf(x[k], z[k]);
        fluid_[k] = type[k] == 0 ? 1.0 : 0.0;
        fluidSingle_[k] = float(fluid_[k]);
        fluidFlag_[k] = type[k] == 0;
    });
    const bool disordered = reduceOverThreads<bool>(
        [&](int t, int threads) {
            const auto [begin, end] = equalChunk(n, t, threads);
            for (long i = std::max(begin, 1L); i < end; ++i)
                if (cellOf_[std::size_t(i - 1)] > cellOf_[std::size_t(i)]) return true;
            return false;
        },
        [](bool a, bool b) { return a || b; });
    if (disordered)
        throw std::logic_error("CellStencil::build: the particles are not in cell order");
    // Runs::openEnded: the particles after each run's end far enough from the cell. Asked
    // once per cell they lie in (the rest of that cell's particles give the same answer):
    // the cells' coordinates, divisions, were most of this loop's time.
    forEachCellInShares(cells, [&](int c) {
        Runs& r = cellRuns_[std::size_t(c)];
        int ix, iz;
        cells.cellCoordsOf(c, ix, iz);
        bool open = r.count > 0;
        for (int k = 0; k < r.count && open; ++k)
            for (int i = r.last[k]; i < r.last[k] + maxLaneCount - 1 && open;) {
                if (i >= n) {
                    open = false;
                    break;
                }
                const int d = cellOf_[std::size_t(i)];
                int jx, jz;
                cells.cellCoordsOf(d, jx, jz);
                open = std::max(std::abs(jx - ix), std::abs(jz - iz)) > reach;
                i = cellStart[std::size_t(d) + 1]; // (past cell d's particles)
            }
        r.openEnded = open;
    });
    wetWallsBefore_.resize(walls_.size() + 1);
    wetWallsBefore_[0] = 0;
    for (std::size_t k = 0; k < walls_.size(); ++k)
        wetWallsBefore_[k + 1] = wetWallsBefore_[k] + fluidAmong(std::size_t(walls_[k]));
    buildBands(cells);
}

CellStencil::WallShare CellStencil::wallShare(int t, int threads) const {
    auto start =
        [&](int thread) { // the first wall with the thread's share of the wet ones before it
            if (thread == 0) return 0;
            if (thread == threads) return int(walls_.size());
            const long target =
                std::lround(wetWallsBefore_.back() * wallBalance_.start(thread, threads));
            return int(std::lower_bound(wetWallsBefore_.begin(), wetWallsBefore_.end(), target) -
                       wetWallsBefore_.begin());
        };
    return {start(t), start(t + 1)};
}

CellStencil::Stretch CellStencil::stretch(int t, int threads) const {
    const int count = int(bands_.size()) - 1;
    auto start = [&](int thread) { // the band boundary nearest thread's share of the work
        if (thread == 0) return 0;
        if (thread == threads) return count;
        const double before = bandWorkBefore_.back() * balance_.start(thread, threads);
        int k = 0;
        while (k < count && bandWorkBefore_[std::size_t(k)] < before)
            ++k;
        if (k > 0 &&
            before - bandWorkBefore_[std::size_t(k) - 1] < bandWorkBefore_[std::size_t(k)] - before)
            --k;
        return k;
    };
    return {start(t), start(t + 1)};
}

void CellStencil::buildBands(const CellList& cells) {
    const int n = int(cellOf_.size()), lines = cells.lineCount();
    auto active = [&](int i) { // something to sum: a fluid particle, or a wall with fluid in reach
        return fluid_[std::size_t(i)] > 0 || cellHasFluid_[std::size_t(cellOf_[std::size_t(i)])];
    };
    // Particles with something to sum before each place in memory.
    std::vector<int>& activeBefore = countBefore_; // (build() is done with it)
    activeBefore.resize(std::size_t(n) + 1);
    activeBefore[0] = 0;
    for (int i = 0; i < n; ++i)
        activeBefore[std::size_t(i) + 1] = activeBefore[std::size_t(i)] + active(i);
    const int work = std::max(64, activeBefore[std::size_t(n)] / 64);
    auto separates = [&](int firstLine, int endLine) { // see bands()
        return endLine - firstLine >= 3 &&
               cells.lineStart(endLine) - cells.lineStart(firstLine + 2) >= maxLaneCount;
    };
    bands_.assign(1, 0);
    int first = 0; // the open band's first line
    for (int end = 1; end <= lines; ++end) {
        const int start = cells.lineStart(first), stop = cells.lineStart(end);
        if (separates(first, end) &&
            activeBefore[std::size_t(stop)] - activeBefore[std::size_t(start)] >= work)
            bands_.push_back(stop), first = end;
    }
    if (cells.lineStart(first) < n) { // the rest: a band of its own, or the last band's end
        if (separates(first, lines) || bands_.size() == 1)
            bands_.push_back(n);
        else
            bands_.back() = n;
    }
    const int count = int(bands_.size()) - 1;
    std::vector<double> bandWork(std::size_t(count), 0.0);
    threadLoop(count, [&](long k) {
        for (int i = bands_[std::size_t(k)]; i < bands_[std::size_t(k) + 1]; ++i) {
            if (!active(i)) continue;
            // its blocks of later candidates (forEachLaterCandidateBlock), and one for the
            // particle's own loads and sums
            const Runs& r = cellRuns_[std::size_t(cellOf_[std::size_t(i)])];
            double blocks = 1;
            for (int l = 0; l < r.count; ++l)
                if (r.last[l] > i + 1)
                    blocks += (r.last[l] - std::max(r.first[l], i + 1) + laneCount - 1) / laneCount;
            bandWork[std::size_t(k)] += blocks;
        }
    });
    bandWorkBefore_.assign(std::size_t(count) + 1, 0.0);
    for (int k = 0; k < count; ++k)
        bandWorkBefore_[std::size_t(k) + 1] =
            bandWorkBefore_[std::size_t(k)] + bandWork[std::size_t(k)];
}

} // namespace nami
