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
                          const std::vector<int>& type, double radius,
                          const std::vector<std::int64_t>* ids) {
    const int n = int(x.size());
    cells_.build(x, z, radius);
    start_.assign(n + 1, 0);
    const double r2 = radius * radius;
    const auto& cs = cells_.cellStart();
    const auto& sorted = cells_.sorted();
    const int nx = cells_.nx(), nz = cells_.nz();

    // The neighbours of i, cell by cell in a fixed order, into buffer[0 .. returned count)
    // as key(j); written without a branch on the distance (which the CPU cannot predict).
    auto gather = [&](int i, std::vector<std::uint64_t>& buffer, auto&& key) {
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
        std::uint64_t* out = buffer.data();
        int count = 0;
        for (int jz = jz0; jz <= jz1; ++jz) // a row's cells are consecutive in 'sorted'
            for (int k = cs[jz * nx + jx0]; k < cs[jz * nx + jx1 + 1]; ++k) {
                const int j = sorted[k];
                const double dx = xi - x[j], dz = zi - z[j];
                out[count] = key(j);
                count += (dx * dx + dz * dz < r2) & (j != i) & (iFluid | (type[j] == 0));
            }
        return count;
    };
    // Id order: each neighbour as one 64-bit key (id, index), sorted without indirection;
    // ids outside 32 bits (a foreign file's) are sorted through the ids themselves.
    const bool keyed = ids && std::all_of(ids->begin(), ids->end(), [](std::int64_t id) {
                           return id >= 0 && id <= std::int64_t(0xffffffffu);
                       });
    auto idKey = [&](int j) { return std::uint64_t((*ids)[j]) << 32 | std::uint32_t(j); };
    auto plainKey = [](int j) { return std::uint64_t(std::uint32_t(j)); };

    // Two visits per particle, counting then filling: the list is allocated once, at its
    // size (no per-thread copies: memory per particle is what the issue counts).
#pragma omp parallel
    {
        std::vector<std::uint64_t> keys;
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i)
            start_[i + 1] = gather(i, keys, plainKey);
#pragma omp single
        {
            for (int i = 0; i < n; ++i)
                start_[i + 1] += start_[i];
            list_.resize(start_[n]);
        }
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            const int count = keyed ? gather(i, keys, idKey) : gather(i, keys, plainKey);
            if (keyed) std::sort(keys.begin(), keys.begin() + count);
            int* row = list_.data() + start_[i];
            for (int k = 0; k < count; ++k)
                row[k] = int(keys[k] & 0xffffffffu);
            if (ids && !keyed)
                std::sort(row, row + count, [&](int a, int b) { return (*ids)[a] < (*ids)[b]; });
        }
    }
}

} // namespace nami
