#pragma once
// Particles scattered at random for the stencil's unit tests, in the stencil's cell order.
#include "nami/neighbours/CellList.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"

#include <random>
#include <vector>

namespace nami::test {
// n particles scattered over w x hgt (some of them wall particles: one in five, or with
// wallsBelow >= 0 those below z = wallsBelow, a bed), sorted into the stencil's cell order
// for search radius 'radius'.
inline Particles scattered(int n, double w, double hgt, double radius, unsigned seed,
                           double wallsBelow = -1) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> ux(0, w), uz(0, hgt), u(-1, 1);
    Particles pa;
    for (int i = 0; i < n; ++i) {
        const double x = ux(random), z = uz(random);
        const bool wall = wallsBelow >= 0 ? z < wallsBelow : i % 5 == 0;
        pa.add(x, z, 1000 * 0.01 * 0.01 * (1 + 0.1 * u(random)), 1000 * (1 + 0.01 * u(random)),
               wall ? ParticleType::Wall : ParticleType::Fluid);
        pa.vx.back() = u(random), pa.vz.back() = u(random);
    }
    CellList cells;
    cells.build(pa.x, pa.z, CellStencil::cellSize(radius));
    pa.permute(std::vector<std::size_t>(cells.sorted().begin(), cells.sorted().end()));
    return pa;
}
} // namespace nami::test
