#include "nami/neighbours/CellList.hpp"

#include "nami/core/ThreadTeam.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace nami {

void CellList::build(const std::vector<double>& x, const std::vector<double>& z, double cellSize) {
    const int n = int(x.size());
    if (n == 0) {
        nx_ = nz_ = 0;
        cellStart_.assign(1, 0);
        sorted_.clear();
        return;
    }
    // The extent and each particle's cell on the solver's threads (the counting and
    // filling below stay serial: their order is the particles').
    struct Box {
        double x0, x1, z0, z1;
    };
    const Box box = reduceOverThreads<Box>(
        [&](int t, int threads) {
            const auto [begin, end] = equalChunk(n, t, threads);
            Box b{x[0], x[0], z[0], z[0]};
            for (long i = begin; i < end; ++i) {
                const double px = x[std::size_t(i)], pz = z[std::size_t(i)];
                b.x0 = std::min(b.x0, px), b.x1 = std::max(b.x1, px);
                b.z0 = std::min(b.z0, pz), b.z1 = std::max(b.z1, pz);
            }
            return b;
        },
        [](Box a, Box b) {
            return Box{std::min(a.x0, b.x0), std::max(a.x1, b.x1), std::min(a.z0, b.z0),
                       std::max(a.z1, b.z1)};
        });
    x0_ = box.x0;
    z0_ = box.z0;
    invSize_ = 1.0 / cellSize;
    nx_ = int((box.x1 - x0_) * invSize_) + 1;
    nz_ = int((box.z1 - z0_) * invSize_) + 1;
    columnMajor_ = nz_ <= nx_;
    const int cells = nx_ * nz_;
    cellIndex_.resize(std::size_t(n));
    threadLoop(n, [&](long i) {
        cellIndex_[std::size_t(i)] = cellOf(x[std::size_t(i)], z[std::size_t(i)]);
    });
    cellStart_.assign(std::size_t(cells) + 1, 0);
    for (int i = 0; i < n; ++i)
        ++cellStart_[std::size_t(cellIndex_[std::size_t(i)]) + 1];
    for (int c = 0; c < cells; ++c)
        cellStart_[std::size_t(c) + 1] += cellStart_[std::size_t(c)];
    sorted_.resize(std::size_t(n));
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i)
        sorted_[std::size_t(fill_[std::size_t(cellIndex_[std::size_t(i)])]++)] = i;
}

int CellList::stencilRuns(int ix, int iz, int reach, int* first, int* last) const {
    const int jz0 = std::max(iz - reach, 0), jz1 = std::min(iz + reach, nz_ - 1);
    const int jx0 = std::max(ix - reach, 0), jx1 = std::min(ix + reach, nx_ - 1);
    int runs = 0;
    if (columnMajor_)
        for (int jx = jx0; jx <= jx1; ++jx, ++runs)
            first[runs] = cellStart_[cellIndex(jx, jz0)],
            last[runs] = cellStart_[cellIndex(jx, jz1) + 1];
    else
        for (int jz = jz0; jz <= jz1; ++jz, ++runs)
            first[runs] = cellStart_[cellIndex(jx0, jz)],
            last[runs] = cellStart_[cellIndex(jx1, jz) + 1];
    return runs;
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& z,
                          const std::vector<int>& type, double radius) {
    const int n = int(x.size());
    CellList cells;
    cells.build(x, z, radius);
    const double r2 = radius * radius;
    for (int k = 0; k < n; ++k)
        if (cells.sorted()[std::size_t(k)] != k)
            throw std::logic_error("NeighbourList::build: the particles are not in cell order");
    constexpr int maxReach = std::numeric_limits<std::int16_t>::max();
    std::atomic<int> worstReach{0};

    // The neighbours of i, cell by cell in a fixed order, into buffer[0 .. returned count)
    // as offsets j - i; written without a branch on the distance (which the CPU cannot
    // predict): every candidate is stored, the count advances only for a neighbour.
    auto gather = [&](int i, std::vector<std::int16_t>& buffer) {
        int ix, iz;
        cells.cellCoords(x[i], z[i], ix, iz);
        int first[3], last[3];
        const int lines = cells.stencilRuns(ix, iz, first, last);
        // In cell order the candidates are the particles first[0] .. last[lines - 1] - 1.
        const int reach = std::max(i - first[0], last[lines - 1] - 1 - i);
        if (reach > maxReach) {
            int seen = worstReach.load();
            while (seen < reach && !worstReach.compare_exchange_weak(seen, reach)) {
            }
            return 0;
        }
        std::size_t candidates = 0;
        for (int l = 0; l < lines; ++l)
            candidates += std::size_t(last[l] - first[l]);
        if (buffer.size() < candidates) buffer.resize(2 * candidates);
        const bool iFluid = type[i] == 0;
        const double xi = x[i], zi = z[i];
        std::int16_t* out = buffer.data();
        int count = 0;
        for (int l = 0; l < lines; ++l)
            for (int j = first[l]; j < last[l]; ++j) {
                const double dx = xi - x[j], dz = zi - z[j];
                out[count] = std::int16_t(j - i);
                count += (dx * dx + dz * dz < r2) & (j != i) & (iFluid | (type[j] == 0));
            }
        return count;
    };

    // Two visits per particle, counting then filling: the list is allocated once, at its
    // size (no per-thread copies: memory per particle is what the issue counts).
    start_.assign(std::size_t(n) + 1, 0);
#pragma omp parallel
    {
        std::vector<std::int16_t> buffer;
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i)
            start_[std::size_t(i) + 1] = gather(i, buffer);
    }
    if (worstReach.load() > 0) // (thrown here: an exception must not leave a parallel region)
        throw std::runtime_error(
            "neighbour list: a particle's neighbours lie up to " +
            std::to_string(worstReach.load()) +
            " places from it in memory, more than its 16-bit offsets hold (32767); the domain "
            "spans " +
            std::to_string(cells.nx()) + " x " + std::to_string(cells.nz()) +
            " kernel radii, and its shorter side must stay under about 1,000 radii");
    for (std::size_t i = 0; i < std::size_t(n); ++i)
        start_[i + 1] += start_[i];
    // Grown by 1/32 when it must grow: resize() alone would double the capacity (the list
    // is the largest item of memory, and a rebuild often needs a few more pairs).
    const std::size_t pairs = std::size_t(start_[std::size_t(n)]);
    if (pairs > offsets_.capacity()) {
        std::vector<std::int16_t>().swap(offsets_);
        offsets_.reserve(pairs + pairs / 32);
    }
    offsets_.resize(pairs);
#pragma omp parallel
    {
        std::vector<std::int16_t> buffer;
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            const int count = gather(i, buffer);
            std::copy(buffer.begin(), buffer.begin() + count,
                      offsets_.begin() + start_[std::size_t(i)]);
        }
    }
}

} // namespace nami
