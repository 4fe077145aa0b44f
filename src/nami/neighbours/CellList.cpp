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

    // Visits the neighbours of i; the same order in the counting and the filling pass.
    auto visit = [&](int i, auto&& emit) {
        int ix, iz;
        cells_.cellCoords(x[i], z[i], ix, iz);
        const bool iFluid = type[i] == 0;
        for (int jz = std::max(iz - 1, 0); jz <= std::min(iz + 1, nz - 1); ++jz)
            for (int jx = std::max(ix - 1, 0); jx <= std::min(ix + 1, nx - 1); ++jx) {
                const int c = jz * nx + jx;
                for (int k = cs[c]; k < cs[c + 1]; ++k) {
                    const int j = sorted[k];
                    if (j == i || (!iFluid && type[j] != 0)) continue;
                    const double dx = x[i] - x[j], dz = z[i] - z[j];
                    if (dx * dx + dz * dz < r2) emit(j);
                }
            }
    };

#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        int count = 0;
        visit(i, [&](int) { ++count; });
        start_[i + 1] = count;
    }
    for (int i = 0; i < n; ++i)
        start_[i + 1] += start_[i];
    list_.resize(start_[n]);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        int k = start_[i];
        visit(i, [&](int j) { list_[k++] = j; });
        if (ids)
            std::sort(list_.begin() + start_[i], list_.begin() + start_[i + 1],
                      [&](int a, int b) { return (*ids)[a] < (*ids)[b]; });
    }
}

} // namespace nami
