#pragma once
// The physical parameters the interaction passes take (Interactions.hpp, Pressures.hpp).
#include "nami/core/Vec2.hpp"
#include "nami/physics/TaitEos.hpp"

namespace nami {

struct InteractionParams {
    TaitEos eos;
    Vec2 g{0, -9.81};
    double alpha = 0, beta = 0;
    double diffusion = 0;                          // delta h c0, 0 = off
    double contactRadius = 0, contactStrength = 0; // wall contact r0 [m], c0^2/r0; 0 = off
};

} // namespace nami
