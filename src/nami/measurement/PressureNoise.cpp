#include "nami/measurement/PressureNoise.hpp"

#include "nami/neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

PressureNoise measurePressureNoise(const Particles& particles, const Kernel& kernel,
                                   double spacing) {
    PressureNoise out;
    if (particles.size() == 0) return out;
    const double radius = kernelRadius(kernel), stencil2 = 2.25 * spacing * spacing;
    constexpr double maxSpread = 2;
    // A copy in cell order, as the neighbour list needs (within a cell the given order:
    // each row's sum runs as it would over the particles as given).
    Particles pa = particles;
    {
        CellList cells;
        cells.build(pa.x, pa.z, radius);
        pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
    }
    NeighbourList nl;
    nl.build(pa.x, pa.z, pa.type, radius);
    double sum2 = 0;
    std::visit(
        [&](const auto& k) {
            for (std::size_t a = 0; a < pa.size(); ++a) {
                if (!pa.isFluid(a)) continue;
                // Weighted sums of the normal equations of p_b ~ c + gx dx_b + gz dz_b.
                double support = pa.m[a] / pa.rho[a] * k.W(0);
                double s0 = 0, sx = 0, sz = 0, sxx = 0, sxz = 0, szz = 0;
                double sp = 0, spx = 0, spz = 0;
                for (int n = nl.start()[a]; n < nl.start()[a + 1]; ++n) {
                    const int b = int(a) + nl.offsets()[std::size_t(n)];
                    const double dx = pa.x[b] - pa.x[a], dz = pa.z[b] - pa.z[a];
                    const double w = pa.m[b] / pa.rho[b] * k.W(std::hypot(dx, dz));
                    support += w;
                    if (dx * dx + dz * dz > stencil2) continue;
                    s0 += w, sx += w * dx, sz += w * dz;
                    sxx += w * dx * dx, sxz += w * dx * dz, szz += w * dz * dz;
                    sp += w * pa.p[b], spx += w * pa.p[b] * dx, spz += w * pa.p[b] * dz;
                }
                if (support < 0.95) continue;
                // c by Cramer's rule on M = [[s0 sx sz] [sx sxx sxz] [sz sxz szz]]: the first
                // row of M^-1 (its cofactors / det) weights each neighbour's pressure,
                //   c = sum_b L_b p_b,  L_b = w_b (i0 + i1 dx_b + i2 dz_b),  sum_b L_b = 1.
                const double det = s0 * (sxx * szz - sxz * sxz) - sx * (sx * szz - sxz * sz) +
                                   sz * (sx * sxz - sxx * sz);
                if (!(std::abs(det) > 0)) continue;
                const double i0 = (sxx * szz - sxz * sxz) / det, i1 = -(sx * szz - sxz * sz) / det,
                             i2 = (sx * sxz - sxx * sz) / det;
                const double c = i0 * sp + i1 * spx + i2 * spz;
                // A stencil nearly on a line (a particle between a jet's two rows of
                // particles, or at a stretched free surface) fits a plane that extrapolates:
                // its value at r_a weights the neighbours by large opposite amounts, and so
                // amplifies their differences (a smooth 6 kPa field read 150 kPa there). Such
                // a fit says nothing of the field's noise: measured are the particles whose
                // plane value is a combination of the neighbours' pressures with absolute
                // weights summing to at most 2 (1 when all weights are positive, as for a
                // stencil centred on the particle: a lattice's 8 neighbours).
                double spread = 0;
                for (int n = nl.start()[a]; n < nl.start()[a + 1]; ++n) {
                    const int b = int(a) + nl.offsets()[std::size_t(n)];
                    const double dx = pa.x[b] - pa.x[a], dz = pa.z[b] - pa.z[a];
                    if (dx * dx + dz * dz > stencil2) continue;
                    const double w = pa.m[b] / pa.rho[b] * k.W(std::hypot(dx, dz));
                    spread += std::abs(w * (i0 + i1 * dx + i2 * dz));
                }
                if (spread > maxSpread) continue;
                const double d = std::abs(pa.p[a] - c);
                sum2 += d * d;
                out.max = std::max(out.max, d);
                ++out.interior;
            }
        },
        kernel);
    if (out.interior) out.rms = std::sqrt(sum2 / double(out.interior));
    return out;
}

} // namespace nami
