#include "nami/geometry/WallLayers.hpp"

#include <cmath>
#include <unordered_map>

namespace nami {

namespace {
// Accepts points at least 'minDistance' from every point accepted before.
class PointSet {
public:
    explicit PointSet(double minDistance) : d_(minDistance) {}
    bool tryAdd(Vec2 p) {
        const long ix = long(std::floor(p.x / d_)), iz = long(std::floor(p.z / d_));
        for (long a = ix - 1; a <= ix + 1; ++a)
            for (long b = iz - 1; b <= iz + 1; ++b) {
                auto it = cells_.find(key(a, b));
                if (it == cells_.end()) continue;
                for (const Vec2& q : it->second)
                    if (norm(p - q) < d_) return false;
            }
        cells_[key(ix, iz)].push_back(p);
        points_.push_back(p);
        return true;
    }
    const std::vector<Vec2>& points() const { return points_; }

private:
    static long long key(long a, long b) { return (long long)(a)*1000003LL + b; }
    double d_;
    std::unordered_map<long long, std::vector<Vec2>> cells_;
    std::vector<Vec2> points_;
};
} // namespace

std::vector<Vec2> fittedWallParticles(const Polygon& solid, double dx, int layers,
                                      const std::function<bool(Vec2, Vec2)>& faceless,
                                      const std::function<bool(Vec2)>& material) {
    const auto& pts = solid.points;
    const std::size_t n = pts.size();
    const double orientation = solid.signedArea() > 0 ? 1.0 : -1.0; // interior on the left if CCW
    PointSet set(0.6 * dx);
    auto inward = [&](Vec2 a, Vec2 b) {
        const Vec2 t = (1 / norm(b - a)) * (b - a);
        return orientation * Vec2{-t.z, t.x};
    };
    for (int k = 0; k < layers; ++k) { // layer by layer, so inner layers never displace outer ones
        const double offset = (k + 0.5) * dx;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 a = pts[i], b = pts[(i + 1) % n];
            if (faceless(a, b)) continue;
            const double len = norm(b - a);
            const int samples = std::max(1, int(std::lround(len / dx)));
            const Vec2 nIn = inward(a, b);
            for (int s = 0; s < samples; ++s) {
                const Vec2 p = a + ((s + 0.5) / samples) * (b - a) + offset * nIn;
                if (solid.contains(p) || material(p)) set.tryAdd(p);
            }
        }
        // Reflex corners (interior angle > 180 deg): a fan between the two inward normals.
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 prev = pts[(i + n - 1) % n], v = pts[i], next = pts[(i + 1) % n];
            if (faceless(prev, v) && faceless(v, next)) continue;
            const double turn = orientation * cross(v - prev, next - v);
            if (turn >= 0) continue; // convex corner: the two bands already cover it
            const Vec2 n1 = inward(prev, v), n2 = inward(v, next);
            double a1 = std::atan2(n1.z, n1.x), a2 = std::atan2(n2.z, n2.x);
            double sweep = a2 - a1;
            while (sweep > M_PI)
                sweep -= 2 * M_PI;
            while (sweep < -M_PI)
                sweep += 2 * M_PI;
            const int steps = std::max(1, int(std::ceil(std::fabs(sweep) * offset / dx)));
            for (int s = 1; s < steps; ++s) {
                const double ang = a1 + sweep * s / steps;
                const Vec2 p = v + offset * Vec2{std::cos(ang), std::sin(ang)};
                if (solid.contains(p) || material(p)) set.tryAdd(p);
            }
        }
    }
    return set.points();
}

double distanceToFaces(const Polygon& solid, Vec2 p,
                       const std::function<bool(Vec2, Vec2)>& faceless) {
    double d = 1e300;
    const auto& pts = solid.points;
    for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++)
        if (!faceless(pts[j], pts[i])) d = std::min(d, distanceToSegment(p, pts[j], pts[i]));
    return d;
}

} // namespace nami
