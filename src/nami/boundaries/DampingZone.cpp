#include "nami/boundaries/DampingZone.hpp"

#include "nami/core/ThreadTeam.hpp"

#include <algorithm>

namespace nami {

void DampingZone::apply(Particles& pa, double dt) const {
    const int n = int(pa.size());
    const double inv = 1 / (xEnd - xStart);
    threadLoop(n, [&](long i) {
        if (pa.type[i] != 0 || pa.x[i] < xStart) return;
        const double s = std::min(1.0, (pa.x[i] - xStart) * inv);
        const double factor = 1 / (1 + dt * strength * s * s);
        pa.vx[i] *= factor;
        pa.vz[i] *= factor;
    });
}

DampingZone readDampingZone(const Dictionary& d) {
    d.checkKeywords({"type", "xStart", "xEnd", "strength"});
    d.getChoice("type", {"dampingZone"});
    DampingZone z;
    z.xStart = d.get<double>("xStart");
    z.xEnd = d.get<double>("xEnd");
    if (z.xEnd <= z.xStart) d.fail("xEnd", "must be greater than xStart");
    z.strength = d.getPositiveOrDefault("strength", 10.0);
    return z;
}

} // namespace nami
