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
                // c by Cramer's rule on [[s0 sx sz] [sx sxx sxz] [sz sxz szz]].
                const double det = s0 * (sxx * szz - sxz * sxz) - sx * (sx * szz - sxz * sz) +
                                   sz * (sx * sxz - sxx * sz);
                if (!(std::abs(det) > 0)) continue;
                const double c = (sp * (sxx * szz - sxz * sxz) - sx * (spx * szz - sxz * spz) +
                                  sz * (spx * sxz - sxx * spz)) /
                                 det;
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
