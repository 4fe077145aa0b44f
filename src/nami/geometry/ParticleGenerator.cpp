#include "nami/geometry/ParticleGenerator.hpp"

#include "nami/geometry/SolidShapes.hpp"
#include "nami/geometry/WallLayers.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/solver/CaseSettings.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace nami {

namespace {

struct FluidRegion {
    std::function<bool(Vec2)> contains;
    Vec2 velocity{0, 0};
    double standingAmplitude = 0;
    int standingMode = 0;
};

Polygon readRegionPolygon(const Dictionary& d) {
    Polygon p{d.get<std::vector<Vec2>>("points")};
    if (p.points.size() < 3) d.fail("points", "needs at least 3 points for a polygon");
    if (std::fabs(p.signedArea()) <= 0) d.fail("points", "encloses no area");
    return p;
}

bool wholeSpacings(double length, double dx) {
    const double n = length / dx;
    return std::fabs(n - std::round(n)) <= 1e-6 * std::max(1.0, n);
}

// A tank side that is not a whole number of spacings: the message says what would fit, the
// spacing nearest dx (within 20 %) that divides both sides, or else the sides nearest this one.
[[noreturn]] void failLattice(const Dictionary& tank, double length, double dx, Vec2 sides) {
    double best = 0;
    const long n0 = std::lround(sides.x / dx);
    for (long k = 0; k <= n0 / 5 + 1; ++k)
        for (const long n : {n0 - k, n0 + k}) {
            const double candidate = n > 0 ? sides.x / double(n) : 0;
            if (candidate > 0 && std::fabs(candidate - dx) <= 0.2 * dx &&
                wholeSpacings(sides.z, candidate) &&
                (best == 0 || std::fabs(candidate - dx) < std::fabs(best - dx)))
                best = candidate;
        }
    const double below = std::floor(length / dx) * dx, above = std::ceil(length / dx) * dx;
    char fit[200];
    if (best > 0)
        std::snprintf(fit, sizeof fit, "dx = %.9g m fits both sides (%ld x %ld)", best,
                      std::lround(sides.x / best), std::lround(sides.z / best));
    else
        std::snprintf(fit, sizeof fit, "no dx within 20 %% fits both sides");
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "gives a tank side of %.9g m, %.6g particle spacings dx = %.9g m: it must be a "
                  "whole number (%s; or make this side %.9g or %.9g m)",
                  length, length / dx, dx, fit, below, above);
    tank.fail("max", msg);
}

} // namespace

GeneratedCase generateParticles(const Dictionary& g, const Dictionary& fluidProps,
                                double kernelRadius, const std::string& caseDir) {
    g.checkKeywords({"dx", "wallLayers", "tank", "solids", "fluid"});
    GeneratedCase out;
    const double dx = out.dx = g.getPositive("dx");
    const int defaultLayers = kernelRadius > 0 ? int(std::ceil(kernelRadius / dx - 1e-9)) : 3;
    out.wallLayers = g.getOrDefault<int>("wallLayers", defaultLayers);
    if (out.wallLayers < 1) g.fail("wallLayers", "must be >= 1");
    if (kernelRadius > 0 && out.wallLayers * dx < kernelRadius - 1e-9)
        g.fail("wallLayers", "is too thin: " + std::to_string(out.wallLayers) + " layers of dx = " +
                                 std::to_string(dx) + " do not fill the kernel radius " +
                                 std::to_string(kernelRadius) + " m (fluid would leak)");
    const int L = out.wallLayers;

    const Dictionary& tank = g.subDict("tank");
    tank.checkKeywords({"min", "max", "walls", "paddleTravel"});
    const Vec2 lo = tank.get<Vec2>("min"), hi = tank.get<Vec2>("max");
    if (hi.x <= lo.x || hi.z <= lo.z) tank.fail("max", "must be above and right of min");
    const Vec2 sides{hi.x - lo.x, hi.z - lo.z};
    for (const double side : {sides.x, sides.z})
        if (!wholeSpacings(side, dx)) failLattice(tank, side, dx, sides);
    const int nx = int(std::lround(sides.x / dx)), nz = int(std::lround(sides.z / dx));
    std::map<std::string, bool> walls = {
        {"left", false}, {"right", false}, {"bottom", false}, {"top", false}, {"paddle", false}};
    for (const auto& w :
         tank.getOrDefault<std::vector<std::string>>("walls", {"left", "right", "bottom"})) {
        if (!walls.count(w))
            tank.fail("walls", "has unknown side '" + w + "'; valid: left right bottom top paddle");
        walls[w] = true;
    }
    if (walls["paddle"] && walls["left"])
        tank.fail("walls", "names both 'left' and 'paddle': the paddle is the left wall");
    // The bed continues behind the paddle so that water following it back stays supported.
    const int travel =
        walls["paddle"]
            ? int(std::ceil(tank.getNonNegativeOrDefault("paddleTravel", 0.5) / dx - 1e-9))
            : 0;
    if (!walls["paddle"] && tank.found("paddleTravel"))
        tank.fail("paddleTravel", "needs a 'paddle' in walls");

    std::vector<std::pair<std::string, Polygon>> solids;
    if (const Dictionary* sd = g.findDict("solids")) {
        for (const auto& e : sd->entries()) {
            if (!e->isDict()) sd->fail(e->keyword, "expects a sub-dictionary { type ...; }");
            Polygon poly = readSolid(*e->dict, caseDir, lo.z, dx);
            for (const Vec2& q : poly.points)
                if (q.x < lo.x - 1e-9 || q.x > hi.x + 1e-9 || q.z < lo.z - 1e-9 ||
                    q.z > hi.z + 1e-9)
                    e->dict->fail("type", "gives a solid reaching outside the tank (point (" +
                                              std::to_string(q.x) + " " + std::to_string(q.z) +
                                              "))");
            solids.emplace_back(e->keyword, std::move(poly));
        }
    }

    std::vector<FluidRegion> regions;
    const Dictionary& fd = g.subDict("fluid");
    for (const auto& e : fd.entries()) {
        if (!e->isDict())
            fd.fail(e->keyword, "expects a sub-dictionary { type box|polygon|level; ... }");
        const Dictionary& r = *e->dict;
        r.checkKeywords(
            {"type", "min", "max", "points", "level", "velocity", "linearStandingWave"});
        FluidRegion region;
        const std::string type = r.getChoice("type", {"box", "polygon", "level"});
        if (type == "box") {
            const Vec2 a = r.get<Vec2>("min"), b = r.get<Vec2>("max");
            if (b.x <= a.x || b.z <= a.z) r.fail("max", "must be above and right of min");
            if (a.x < lo.x - 1e-9 || b.x > hi.x + 1e-9 || a.z < lo.z - 1e-9 || b.z > hi.z + 1e-9)
                r.fail("max", "puts the water region outside the tank");
            region.contains = [a, b](Vec2 p) {
                return p.x >= a.x && p.x <= b.x && p.z >= a.z && p.z <= b.z;
            };
        } else if (type == "polygon") {
            Polygon poly = readRegionPolygon(r);
            region.contains = [poly](Vec2 p) { return poly.contains(p); };
        } else {
            const double level = r.get<double>("level");
            if (level <= lo.z || level > hi.z)
                r.fail("level", "must lie between the tank bottom and top");
            region.contains = [level](Vec2 p) { return p.z <= level; };
        }
        region.velocity = r.getOrDefault<Vec2>("velocity", Vec2{0, 0});
        if (const Dictionary* sw = r.findDict("linearStandingWave")) {
            sw->checkKeywords({"amplitude", "mode"});
            region.standingAmplitude = sw->getPositive("amplitude");
            region.standingMode = sw->getOrDefault<int>("mode", 1);
            if (region.standingMode < 1) sw->fail("mode", "must be >= 1");
        }
        regions.push_back(region);
    }

    // A solid's faces that lie on the tank's own sides face no water: they get no wall
    // particles (the tank's walls are there).
    auto onTankSide = [&](Vec2 a, Vec2 b) {
        const double e = 1e-9 * std::max(1.0, hi.x - lo.x);
        return (std::fabs(a.x - lo.x) < e && std::fabs(b.x - lo.x) < e) ||
               (std::fabs(a.x - hi.x) < e && std::fabs(b.x - hi.x) < e) ||
               (std::fabs(a.z - lo.z) < e && std::fabs(b.z - lo.z) < e) ||
               (std::fabs(a.z - hi.z) < e && std::fabs(b.z - hi.z) < e);
    };
    // No water inside a solid, nor within dx/2 of a face (the first wall layer is dx/2
    // inside it, so water and wall particles stay about dx apart).
    auto blockedBySolid = [&](Vec2 p) {
        for (const auto& s : solids)
            if (s.second.contains(p) || distanceToFaces(s.second, p, onTankSide) < 0.5 * dx - 1e-12)
                return true;
        return false;
    };

    // Fluid first, so fluid particles get the low ids.
    Particles& pa = out.particles;
    std::vector<int> column;
    std::vector<const FluidRegion*> regionOf;
    const double rho0 = fluidProps.getPositiveOrDefault("rho0", 1000.0);
    const double mass = rho0 * dx * dx;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nz; ++j) {
            const Vec2 p{lo.x + (i + 0.5) * dx, lo.z + (j + 0.5) * dx};
            if (blockedBySolid(p)) continue;
            const FluidRegion* owner = nullptr;
            for (const auto& r : regions)
                if (r.contains(p)) owner = &r;
            if (!owner) continue;
            pa.add(p.x, p.z, mass, rho0, ParticleType::Fluid);
            column.push_back(i);
            regionOf.push_back(owner);
        }
    if (pa.size() == 0)
        fd.fail(fd.entries().empty() ? "fluid" : fd.entries()[0]->keyword,
                "fills no lattice point with water (region outside the tank or inside a solid?)");

    // Fluid properties need the water depth of the particles just made (sound speed).
    const FluidProperties fluid = readFluidProperties(fluidProps, waterDepth(pa, dx));
    const TaitEos eos(fluid.rho0, fluid.c0, fluid.gamma);
    out.c0 = fluid.c0;
    const double gmag = norm(fluid.g);
    std::vector<double> surface(nx, -1e300);
    for (std::size_t k = 0; k < pa.size(); ++k)
        surface[column[k]] = std::max(surface[column[k]], pa.z[k] + 0.5 * dx);
    for (std::size_t k = 0; k < pa.size(); ++k) {
        pa.rho[k] = eos.hydrostaticDensity(surface[column[k]] - pa.z[k], gmag);
        pa.p[k] = eos.pressure(pa.rho[k]);
        const FluidRegion& r = *regionOf[k];
        pa.vx[k] = r.velocity.x;
        pa.vz[k] = r.velocity.z;
        if (r.standingAmplitude > 0) {
            // Linear standing wave, eta = -A cos(k x) sin(omega t), from a flat surface.
            double zTop = -1e300, zBot = 1e300;
            for (std::size_t q = 0; q < pa.size(); ++q)
                if (regionOf[q] == &r)
                    zTop = std::max(zTop, pa.z[q] + 0.5 * dx),
                    zBot = std::min(zBot, pa.z[q] - 0.5 * dx);
            const double depth = zTop - zBot;
            const double kw = r.standingMode * M_PI / (hi.x - lo.x);
            const double omega = std::sqrt(gmag * kw * std::tanh(kw * depth));
            const double A = r.standingAmplitude, xr = pa.x[k] - lo.x, zr = pa.z[k] - zBot;
            pa.vx[k] = A * omega * std::cosh(kw * zr) / std::sinh(kw * depth) * std::sin(kw * xr);
            pa.vz[k] = -A * omega * std::sinh(kw * zr) / std::sinh(kw * depth) * std::cos(kw * xr);
        }
    }

    // Walls: the tank's sides (the left one may be a piston paddle), then solid bodies,
    // L layers deep.
    const bool leftWall = walls["left"] || walls["paddle"];
    for (int i = -L - travel; i < nx + L; ++i)
        for (int j = -L; j < nz + L; ++j) {
            const bool inside = i >= 0 && i < nx && j >= 0 && j < nz;
            const Vec2 p{lo.x + (i + 0.5) * dx, lo.z + (j + 0.5) * dx};
            if (inside) continue;
            if (walls["paddle"] && i < 0 && i >= -L && j >= 0 && j < nz) {
                pa.add(p.x, p.z, mass, rho0, ParticleType::Paddle);
                continue;
            }
            const bool bottom = j < 0 && walls["bottom"] && (i >= -L || walls["paddle"]);
            const bool wall =
                (i < 0 && i >= -L && leftWall && j < nz && (walls["left"] || j < 0)) ||
                (i >= nx && walls["right"] && j < nz) || bottom ||
                (j >= nz && walls["top"] && i >= -L);
            if (wall) pa.add(p.x, p.z, mass, rho0, ParticleType::Wall);
        }
    // Solids' layers may run on into the tank's walls (below the floor, beyond a side);
    // the tank's own particles that they come within 0.6 dx of give way to them.
    auto inTankWalls = [&](Vec2 p) {
        const double e = 1e-9 * dx;
        return p.z < lo.z - e || p.x < lo.x - e || p.x > hi.x + e || p.z > hi.z + e;
    };
    std::vector<Vec2> fitted;
    for (const auto& s : solids)
        for (const Vec2& p : fittedWallParticles(s.second, dx, L, onTankSide, inTankWalls))
            fitted.push_back(p);
    if (!fitted.empty()) {
        CellList near;
        std::vector<double> fx, fz;
        for (const Vec2& p : fitted)
            fx.push_back(p.x), fz.push_back(p.z);
        near.build(fx, fz, dx);
        std::vector<std::size_t> keep;
        for (std::size_t k = 0; k < pa.size(); ++k) {
            bool covered = false;
            if (pa.type[k] == int(ParticleType::Wall)) {
                int ix, iz;
                near.cellCoords(pa.x[k], pa.z[k], ix, iz);
                for (int jz = std::max(iz - 1, 0); jz <= std::min(iz + 1, near.nz() - 1) && !covered; ++jz)
                    for (int jx = std::max(ix - 1, 0); jx <= std::min(ix + 1, near.nx() - 1); ++jx) {
                        const int c = near.cellIndex(jx, jz);
                        for (int q = near.cellStart()[c]; q < near.cellStart()[c + 1]; ++q) {
                            const int f = near.sorted()[q];
                            if (std::hypot(fx[f] - pa.x[k], fz[f] - pa.z[k]) < 0.6 * dx) covered = true;
                        }
                    }
            }
            if (!covered) keep.push_back(k);
        }
        pa.permute(keep);
        for (std::size_t k = 0; k < pa.size(); ++k) // fluid (first) keeps its ids
            pa.id[k] = std::int64_t(k);
    }
    for (const Vec2& p : fitted)
        pa.add(p.x, p.z, mass, rho0, ParticleType::Wall);
    for (std::size_t k = 0; k < pa.size(); ++k)
        if (!pa.isFluid(k)) pa.p[k] = 0;

    // Outlines: the fluid-side faces of the tank walls and every solid.
    std::vector<Vec2> tankLine;
    if (walls["left"]) tankLine.push_back({lo.x, hi.z});
    if (walls["paddle"]) {
        out.outlines.push_back({"paddle", {{lo.x, lo.z}, {lo.x, hi.z}}, false});
        tankLine.push_back({lo.x - travel * dx, lo.z});
    }
    tankLine.push_back(lo);
    tankLine.push_back({hi.x, lo.z});
    if (walls["right"]) tankLine.push_back(hi);
    out.outlines.push_back({"tank", tankLine, false});
    for (const auto& s : solids)
        out.outlines.push_back({s.first, s.second.points, true});
    return out;
}

} // namespace nami
