#include "nami/measurement/SurfaceGauges.hpp"

#include "nami/neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

GaugeSettings readGaugeSettings(const Dictionary& d, double dx,
                                const std::vector<std::string>& extraKeywords) {
    std::vector<std::string> allowed = {"gauges",          "zMin",     "zMax", "dz",
                                        "stillWaterLevel", "threshold"};
    allowed.insert(allowed.end(), extraKeywords.begin(), extraKeywords.end());
    d.checkKeywords(allowed);
    GaugeSettings s;
    s.zMin = d.get<double>("zMin");
    s.zMax = d.get<double>("zMax");
    if (s.zMax <= s.zMin) d.fail("zMax", "must be above zMin");
    const Dictionary& g = d.subDict("gauges");
    for (const auto& e : g.entries()) {
        if (e->keyword == "FoamFile") continue;
        const bool own = parseValues(e->tokens).size() == 1 && parseValues(e->tokens)[0].isList;
        if (own) {
            const Vec2 xz = g.get<Vec2>(e->keyword);
            if (xz.z >= s.zMax) g.fail(e->keyword, "has its bottom above zMax");
            s.gauges.push_back({e->keyword, xz.x, xz.z});
        } else {
            s.gauges.push_back({e->keyword, g.get<double>(e->keyword), s.zMin});
        }
    }
    if (s.gauges.empty()) d.fail("gauges", "lists no gauge; give e.g. gauges { G1 1.0; }");
    s.dz = d.getPositiveOrDefault("dz", dx / 4);
    s.stillWaterLevel = d.getOrDefault<double>("stillWaterLevel", 0.0);
    s.threshold = d.getPositiveOrDefault("threshold", 0.5);
    if (s.threshold >= 1) d.fail("threshold", "must be between 0 and 1 (a volume fraction)");
    return s;
}

SurfaceGauges::SurfaceGauges(GaugeSettings settings, Kernel kernel, double rho0)
    : settings_(std::move(settings)), kernel_(kernel), rho0_(rho0) {}

std::vector<double> SurfaceGauges::measure(const Particles& pa) const {
    std::vector<std::pair<double, double>> lines;
    for (const Gauge& g : settings_.gauges)
        lines.push_back({g.x, g.zMin});
    return elevations(pa, lines);
}

double SurfaceGauges::elevation(const Particles& pa, double x, double zMin) const {
    return elevations(pa, {{x, zMin}}).front();
}

std::vector<double>
SurfaceGauges::elevations(const Particles& pa,
                          const std::vector<std::pair<double, double>>& lines) const {
    // Fluid particles within a kernel radius of a gauge line only, binned once for all.
    const double radius = kernelRadius(kernel_);
    // Taken in id order, so the sums do not depend on where particles sit in memory.
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (!pa.isFluid(i)) continue;
        bool close = false;
        for (const auto& line : lines)
            close = close || std::abs(pa.x[i] - line.first) < radius;
        if (close) near.push_back(i);
    }
    std::sort(near.begin(), near.end(),
              [&](std::size_t a, std::size_t b) { return pa.id[a] < pa.id[b]; });
    std::vector<double> fx, fz, fv;
    for (const std::size_t i : near)
        fx.push_back(pa.x[i]), fz.push_back(pa.z[i]), fv.push_back(pa.m[i] / rho0_);
    std::vector<double> eta;
    if (fx.empty()) {
        for (const auto& line : lines)
            eta.push_back(line.second - settings_.stillWaterLevel);
        return eta;
    }
    CellList cells;
    cells.build(fx, fz, radius);
    const auto& cs = cells.cellStart();
    const auto& sorted = cells.sorted();

    // (Most candidates of the 3 x 3 cells lie beyond the kernel: their squared distance
    // passes them over before the square root.)
    const double radius2 = radius * radius;
    auto phiWith = [&](const auto& kernel, double px, double pz) {
        int ix, iz;
        cells.cellCoords(px, pz, ix, iz);
        double sum = 0;
        for (int jz = std::max(iz - 1, 0); jz <= std::min(iz + 1, cells.nz() - 1); ++jz)
            for (int jx = std::max(ix - 1, 0); jx <= std::min(ix + 1, cells.nx() - 1); ++jx) {
                const int c = cells.cellIndex(jx, jz);
                for (int k = cs[c]; k < cs[c + 1]; ++k) {
                    const int j = sorted[k];
                    const double dx = px - fx[j], dz = pz - fz[j];
                    const double r2 = dx * dx + dz * dz;
                    if (r2 < radius2) sum += fv[j] * kernel.W(std::sqrt(r2));
                }
            }
        return sum;
    };
    auto phi = [&](double px, double pz) {
        return std::visit([&](const auto& kernel) { return phiWith(kernel, px, pz); }, kernel_);
    };

    const double thr = settings_.threshold;
    for (const auto& [x, zMin] : lines) {
        const int samples = int(std::floor((settings_.zMax - zMin) / settings_.dz + 1e-9)) + 1;
        // Up from zMin to the first wet sample (phi >= threshold; near the bed phi is low
        // because walls are not counted), then on to the first dry one above it.
        double surface = zMin;
        bool wet = false;
        double prev = 0;
        for (int s = 0; s < samples; ++s) {
            const double z = zMin + s * settings_.dz;
            const double cur = phi(x, z);
            if (!wet) {
                wet = cur >= thr;
            } else if (cur < thr) {
                surface = z - settings_.dz * (thr - cur) / (prev - cur);
                break;
            }
            prev = cur;
            if (wet && s == samples - 1) surface = settings_.zMax; // wet to the top
        }
        eta.push_back(surface - settings_.stillWaterLevel);
    }
    return eta;
}

} // namespace nami
