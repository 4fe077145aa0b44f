#pragma once
// CellList: particles binned into square cells of side >= the kernel radius, so every
// neighbour of a particle lies in its own or the 8 surrounding cells.
// Cells are numbered along the domain's shorter side first (down a column of a flume),
// so the 3 x 3 cells around a particle are three runs of consecutive cells, each a short
// run of particles once memory is in cell order: neighbours are near in memory too.
#include "nami/core/ThreadTeam.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nami {

class CellList {
public:
    void build(const std::vector<double>& x, const std::vector<double>& z, double cellSize);
    // Frees the memory (a build reuses the last one's: no fresh pages at each rebuild).
    void release() {
        for (auto* v : {&cellStart_, &sorted_, &cellIndex_, &fill_})
            std::vector<int>().swap(*v);
    }

    int nx() const { return nx_; }
    int nz() const { return nz_; }
    int cellIndex(int ix, int iz) const { return columnMajor_ ? ix * nz_ + iz : iz * nx_ + ix; }
    // The inverse: cell c's coordinates.
    void cellCoordsOf(int c, int& ix, int& iz) const {
        if (columnMajor_)
            ix = c / nz_, iz = c % nz_;
        else
            iz = c / nx_, ix = c % nx_;
    }
    // (inline: called for every particle at every rebuild)
    int cellOf(double px, double pz) const {
        int ix, iz;
        cellCoords(px, pz, ix, iz);
        return cellIndex(ix, iz);
    }
    void cellCoords(double px, double pz, int& ix, int& iz) const {
        ix = std::clamp(int((px - x0_) * invSize_), 0, nx_ - 1);
        iz = std::clamp(int((pz - z0_) * invSize_), 0, nz_ - 1);
    }
    // Particles of cell c: sorted()[cellStart()[c] .. cellStart()[c+1]).
    const std::vector<int>& cellStart() const { return cellStart_; }
    const std::vector<int>& sorted() const { return sorted_; }
    // The same, to reorder within a cell (the cells' ranges stay as they are).
    std::vector<int>& sorted() { return sorted_; }
    // The 3 x 3 cells around cell (ix, iz) as runs of consecutive entries of sorted():
    // [first[r], last[r]) for r < the returned count (at most 3), in cell order.
    int stencilRuns(int ix, int iz, int first[3], int last[3]) const {
        return stencilRuns(ix, iz, 1, first, last);
    }
    // The same for the (2 reach + 1)^2 cells around it: at most 2 reach + 1 runs.
    int stencilRuns(int ix, int iz, int reach, int* first, int* last) const;
    // Lines: the columns of cells (rows, where cells are numbered along a row first), each
    // one range of consecutive entries of sorted(): line k is [lineStart(k), lineStart(k+1)).
    int lineCount() const { return columnMajor_ ? nx_ : nz_; }
    int lineStart(int k) const { return cellStart_[std::size_t(k * (columnMajor_ ? nz_ : nx_))]; }
    // The cells [first, end) thread t of 'threads' takes in a loop over the cells
    // (forEachCellInShares): an equal share of the cells and their particles counted
    // together (a loop over the cells does something for each, and more for each particle),
    // split where c + cellStart()[c] reaches the thread's share of their sum. Equal chunks
    // of cells gave one thread the water and the other the air: the rebuild's loops over cells
    // (the sort within each cell, the stencil's runs, the open-ended runs) took 2.3 times as
    // long on one thread as on the other (dam break dx 0.02, 2 threads); equal shares of the
    // particles alone left the other thread the sparse cells, 1.4 to 2.6 times as long.
    struct CellShare {
        int first, end;
    };
    CellShare cellShare(int t, int threads) const {
        const int cells = int(cellStart_.size()) - 1;
        auto start = [&](int thread) {
            if (thread == 0) return 0;
            if (thread == threads) return cells;
            const long target = (long(cells) + cellStart_.back()) * thread / threads;
            int lo = 0, hi = cells; // the first cell c with c + cellStart_[c] >= target
            while (lo < hi) {
                const int mid = (lo + hi) / 2;
                if (mid + long(cellStart_[std::size_t(mid)]) < target)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo;
        };
        return {start(t), start(t + 1)};
    }

private:
    double x0_ = 0, z0_ = 0, invSize_ = 1;
    int nx_ = 0, nz_ = 0;
    bool columnMajor_ = true;
    std::vector<int> cellStart_, sorted_;
    std::vector<int> cellIndex_, fill_; // build()'s scratch, kept for the next build
};

// body(c) for every cell c, each thread over its cellShare.
template <class Body> void forEachCellInShares(const CellList& cells, Body&& body) {
    ThreadTeam::shared().run([&](int t, int threads) {
        const auto [first, end] = cells.cellShare(t, threads);
        for (int c = first; c < end; ++c)
            body(c);
    });
}

// NeighbourList: for each particle, the particles within 'radius' (compressed rows).
// Pairs between two non-fluid particles are left out: no physics needs them.
// The particles must be in cell order (memory sorted by the cells of a CellList of this
// radius built from the same positions: Simulation keeps memory so, see there): a row then
// holds its neighbours as 16-bit offsets from the particle's own index, half the memory of
// indices. (Rows of 8-bit offsets in runs, 1.3 bytes per pair, were measured too: 40 bytes
// per particle less, 10-15 % slower, for the decoding.) Each row lists its neighbours cell
// by cell (cells in index order) and, within a cell, in memory order: a fixed function of
// the positions and of the order in memory, whatever the thread count.
class NeighbourList {
public:
    // Throws std::logic_error when the input is not in cell order, std::runtime_error
    // when a neighbour lies over 32767 places away in memory (a domain over about 1,000
    // kernel radii on both sides).
    void build(const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type, double radius);
    // Neighbours of i: i + offsets()[k] for k in [start()[i], start()[i+1]).
    const std::vector<int>& start() const { return start_; }
    const std::vector<std::int16_t>& offsets() const { return offsets_; }
    std::size_t pairCount() const { return offsets_.size(); }
    // Frees the rows (their memory returns to the system); build() makes them again.
    void release() {
        std::vector<std::int16_t>().swap(offsets_);
        std::vector<int>().swap(start_);
    }

private:
    std::vector<int> start_;
    std::vector<std::int16_t> offsets_;
};

} // namespace nami
