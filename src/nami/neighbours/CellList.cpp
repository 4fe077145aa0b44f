#include "nami/neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

void CellList::build(const std::vector<double>& x, const std::vector<double>& z, double cellSize) {
    const int n = int(x.size());
    if (n == 0) {
        nx_ = nz_ = 0;
        cellStart_.assign(1, 0);
        sorted_.clear();
        return;
    }
    const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
    const auto [zmin, zmax] = std::minmax_element(z.begin(), z.end());
    x0_ = *xmin;
    z0_ = *zmin;
    invSize_ = 1.0 / cellSize;
    nx_ = int((*xmax - x0_) * invSize_) + 1;
    nz_ = int((*zmax - z0_) * invSize_) + 1;
    const int cells = nx_ * nz_;
    cellIndex_.resize(n);
    cellStart_.assign(cells + 1, 0);
    for (int i = 0; i < n; ++i) {
        cellIndex_[i] = cellOf(x[i], z[i]);
        ++cellStart_[cellIndex_[i] + 1];
    }
    for (int c = 0; c < cells; ++c)
        cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(n);
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i)
        sorted_[fill[cellIndex_[i]]++] = i;
}

void CellList::cellCoords(double px, double pz, int& ix, int& iz) const {
    ix = std::clamp(int((px - x0_) * invSize_), 0, nx_ - 1);
    iz = std::clamp(int((pz - z0_) * invSize_), 0, nz_ - 1);
}

int CellList::cellOf(double px, double pz) const {
    int ix, iz;
    cellCoords(px, pz, ix, iz);
    return iz * nx_ + ix;
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& z,
                          const std::vector<int>& type, double radius) {
    const int n = int(x.size());
    cells_.build(x, z, radius);
    start_.assign(n + 1, 0);
    const double r2 = radius * radius;
    const auto& cs = cells_.cellStart();
    const auto& sorted = cells_.sorted();
    const int nx = cells_.nx(), nz = cells_.nz();

    // The neighbours of i, cell by cell in a fixed order, into buffer[0 .. returned count);
    // written without a branch on the distance (which the CPU cannot predict): every
    // candidate is stored, the count advances only for a neighbour.
    auto gather = [&](int i, std::vector<int>& buffer) {
        int ix, iz;
        cells_.cellCoords(x[i], z[i], ix, iz);
        const int jz0 = std::max(iz - 1, 0), jz1 = std::min(iz + 1, nz - 1);
        const int jx0 = std::max(ix - 1, 0), jx1 = std::min(ix + 1, nx - 1);
        std::size_t candidates = 0;
        for (int jz = jz0; jz <= jz1; ++jz)
            candidates += cs[jz * nx + jx1 + 1] - cs[jz * nx + jx0];
        if (buffer.size() < candidates) buffer.resize(2 * candidates);
        const bool iFluid = type[i] == 0;
        const double xi = x[i], zi = z[i];
        int* out = buffer.data();
        int count = 0;
        for (int jz = jz0; jz <= jz1; ++jz) // a row's cells are consecutive in 'sorted'
            for (int k = cs[jz * nx + jx0]; k < cs[jz * nx + jx1 + 1]; ++k) {
                const int j = sorted[k];
                const double dx = xi - x[j], dz = zi - z[j];
                out[count] = j;
                count += (dx * dx + dz * dz < r2) & (j != i) & (iFluid | (type[j] == 0));
            }
        return count;
    };

    // Two visits per particle, counting then filling: the list is allocated once, at its
    // size (no per-thread copies: memory per particle is what the issue counts).
#pragma omp parallel
    {
        std::vector<int> buffer;
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i)
            start_[i + 1] = gather(i, buffer);
#pragma omp single
        {
            for (int i = 0; i < n; ++i)
                start_[i + 1] += start_[i];
            // Grown by 1/16 when it must grow: resize() alone would double the capacity
            // (the list is most of the memory, and a rebuild often needs a few more pairs).
            const std::size_t pairs = std::size_t(start_[n]);
            if (pairs > list_.capacity()) {
                std::vector<int>().swap(list_);
                list_.reserve(pairs + pairs / 16);
            }
            list_.resize(pairs);
        }
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            const int count = gather(i, buffer);
            std::copy(buffer.begin(), buffer.begin() + count, list_.begin() + start_[i]);
        }
    }
}

} // namespace nami
