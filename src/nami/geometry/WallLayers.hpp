#pragma once
// Boundary-fitted wall particles for a solid outline: each face is sampled at about dx
// along its length and the samples are offset (k + 1/2) dx into the solid, k = 0..layers-1,
// so the particles follow straight and curved faces alike; reflex corners get fans of
// particles at the same radii; points closer than 0.6 dx to one already placed are dropped.
#include "nami/geometry/Polygon.hpp"

#include <functional>
#include <vector>

namespace nami {

// 'faceless(a, b)': edges that face no water (e.g. lying on the tank's sides) get no layers.
// 'material(p)': where wall particles may go besides the solid itself (the tank's walls),
// so a solid standing on the tank floor keeps its full layers where it is thinner than
// they are (the toe of a slope): clipped there, layers and floor rows would leave a
// channel between them that water finds.
std::vector<Vec2> fittedWallParticles(const Polygon& solid, double dx, int layers,
                                      const std::function<bool(Vec2, Vec2)>& faceless,
                                      const std::function<bool(Vec2)>& material);

// Distance from p to the nearest edge of 'solid' that faces water.
double distanceToFaces(const Polygon& solid, Vec2 p,
                       const std::function<bool(Vec2, Vec2)>& faceless);

} // namespace nami
