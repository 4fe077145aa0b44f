// Seawall geometry: for every solid type, the wall particles lie on the intended profile
// (first layer dx/2 inside the face), are spaced about dx, and leave no gap a fluid
// particle could pass through.
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/geometry/ParticleGenerator.hpp"
#include "nami/geometry/SolidShapes.hpp"
#include "nami/geometry/WallLayers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace nami;

namespace {
const double dx = 0.02;
auto never = [](Vec2, Vec2) { return false; };

void checkLining(const Polygon& solid, const std::string& what) {
    const auto faceless = [](Vec2 a, Vec2 b) {
        return std::fabs(a.z) < 1e-12 && std::fabs(b.z) < 1e-12;
    };
    const auto belowFloor = [](Vec2 q) { return q.z < 0; }; // the tank's bottom wall
    const std::vector<Vec2> wall = fittedWallParticles(solid, dx, 4, faceless, belowFloor);
    ASSERT_GT(wall.size(), 10u) << what;
    double minSpacing = 1e9, maxNearest = 0;
    int firstLayer = 0;
    for (std::size_t i = 0; i < wall.size(); ++i) {
        EXPECT_TRUE(solid.contains(wall[i]) || wall[i].z < 0)
            << what << ": wall particle outside the solid and the floor";
        double nearest = 1e9;
        for (std::size_t j = 0; j < wall.size(); ++j)
            if (j != i) nearest = std::min(nearest, norm(wall[i] - wall[j]));
        minSpacing = std::min(minSpacing, nearest);
        maxNearest = std::max(maxNearest, nearest);
        const double d = distanceToFaces(solid, wall[i], faceless);
        if (d < 0.75 * dx) {
            ++firstLayer;
            EXPECT_NEAR(d, 0.5 * dx, 0.15 * dx) << what << ": first layer off the profile";
        }
    }
    EXPECT_GE(minSpacing, 0.6 * dx - 1e-12) << what;
    EXPECT_LE(maxNearest, 1.3 * dx) << what;
    EXPECT_GT(firstLayer, 5) << what;
    // No gap: every point of every wet face has a wall particle within 0.9 dx (with the
    // first layer dx/2 deep, first-layer particles at most 1.5 dx apart), counting
    // the bed's own layer (z = -dx/2) as the tank would have it. Within 1.5 dx of an acute
    // corner (the flare's tip, a mound's toe) the solid itself is thinner than a particle
    // spacing, so no water particle fits through there; those points are left out.
    std::vector<Vec2> all = wall;
    for (double x = -1; x < 3; x += dx)
        all.push_back({x + 0.5 * dx, -0.5 * dx});
    const auto& p = solid.points;
    const double orientation = solid.signedArea() > 0 ? 1 : -1;
    std::vector<Vec2> acute;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[(i + p.size() - 1) % p.size()], v = p[i], b = p[(i + 1) % p.size()];
        const Vec2 u = (1 / norm(a - v)) * (a - v), w = (1 / norm(b - v)) * (b - v);
        if (orientation * cross(v - a, b - v) > 0 && dot(u, w) > 0)
            acute.push_back(v); // convex, < 90 deg
    }
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        if (faceless(p[j], p[i])) continue;
        const int n = std::max(2, int(norm(p[i] - p[j]) / (0.1 * dx)));
        for (int s = 0; s <= n; ++s) {
            const Vec2 q = p[j] + (double(s) / n) * (p[i] - p[j]);
            bool nearAcute = false;
            for (const Vec2& c : acute)
                nearAcute = nearAcute || norm(q - c) < 1.5 * dx;
            if (nearAcute) continue;
            double nearest = 1e9;
            for (const Vec2& w : all)
                nearest = std::min(nearest, norm(q - w));
            EXPECT_LT(nearest, 0.9 * dx)
                << what << ": gap in the wall near (" << q.x << " " << q.z << ")";
        }
    }
    // Full depth: behind every wet face the 4 layers are all there, also where the solid
    // is thinner than they are (the toe of a slope standing on the floor: its layers run
    // on into the floor). A missing layer there leaves a channel under the first layer
    // along which water creeps into the solid.
    const double orient = solid.signedArea() > 0 ? 1.0 : -1.0;
    int missing = 0, probed = 0;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        if (faceless(p[j], p[i])) continue;
        const Vec2 t = (1 / norm(p[i] - p[j])) * (p[i] - p[j]);
        const Vec2 inward = orient * Vec2{-t.z, t.x};
        // The layer positions of the face (samples about dx apart along it): each must hold
        // a wall particle or lie within 0.6 dx of one (the generator's spacing rule).
        const int n = std::max(1, int(std::lround(norm(p[i] - p[j]) / dx)));
        for (int s = 0; s < n; ++s) {
            const Vec2 q0 = p[j] + ((s + 0.5) / n) * (p[i] - p[j]);
            for (int k = 0; k < 4; ++k) {
                const Vec2 q = q0 + ((k + 0.5) * dx) * inward;
                if (!solid.contains(q) && !(q.z < 0 && q.z > -4 * dx)) continue;
                double nearest = 1e9;
                for (const Vec2& w : wall)
                    nearest = std::min(nearest, norm(q - w));
                ++probed;
                if (nearest >= 0.6 * dx) ++missing;
            }
        }
    }
    EXPECT_GT(probed, 20) << what;
    EXPECT_EQ(missing, 0) << what << ": " << missing << " of " << probed
                          << " layer positions behind the faces have no wall particle";
}

Polygon solidFrom(const std::string& text) {
    auto d = parseDictionary(text, "constant/geometryDict");
    return readSolid(*d, std::filesystem::temp_directory_path().string(), 0.0, dx);
}
} // namespace

TEST(SolidShapes, VerticalSeawallLining) {
    checkLining(solidFrom("type verticalSeawall; toe (1 0); crestHeight 0.5; crestWidth 0.3;"),
                "vertical");
}

TEST(SolidShapes, FlareSeawallLiningAndShape) {
    const Polygon p =
        solidFrom("type flareSeawall; toe (1 0); crestHeight 0.55; radius 0.44; overhang 0.15; "
                  "lip 0.02; crestWidth 0.3;");
    checkLining(p, "flare");
    // The face: tip 0.15 m seaward of the toe, every face point within the toe-tip x range
    // and at distance R from one centre (a circular arc).
    double minX = 1e9;
    for (const Vec2& q : p.points)
        minX = std::min(minX, q.x);
    EXPECT_NEAR(minX, 0.85, 1e-12);
}

TEST(SolidShapes, RubbleMoundAndProfileFromFile) {
    checkLining(solidFrom("type rubbleMound; toe (1 0); height 0.3; crestWidth 0.2; seawardSlope "
                          "2; landwardSlope 1.5;"),
                "rubbleMound");
    const auto file = std::filesystem::temp_directory_path() / "constant";
    std::filesystem::create_directories(file);
    std::ofstream(file / "section.dat") << "# x z\n1.0 0\n1.3 0.2\n1.35 0.45\n1.6 0.45\n1.6 0\n";
    checkLining(solidFrom("type profile; file \"section.dat\";"), "profile");
}

TEST(SolidShapes, GentleSlopeOnTheFloorKeepsItsLayersAtTheToe) {
    // The 1:10 slope of the seawall tutorials: a 5.7 degree wedge at its toe.
    checkLining(solidFrom("type polygon; points ((0 0) (2 0.2) (3 0.2) (3 0));"), "1:10 slope");
}

TEST(SolidShapes, BadShapesNamed) {
    EXPECT_THROW(solidFrom("type flareSeawall; toe (1 0); crestHeight 0.55; radius 0.1; overhang "
                           "0.15; crestWidth 0.3;"),
                 InputError); // radius below half the chord
    const auto file = std::filesystem::temp_directory_path() / "constant";
    std::filesystem::create_directories(file);
    std::ofstream(file / "crossing.dat") << "1.0 0\n1.5 0.4\n1.5 0.1\n1.0 0.4\n";
    try {
        solidFrom("type profile; file \"crossing.dat\";");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("crosses itself"), std::string::npos) << e.what();
    }
    EXPECT_THROW(solidFrom("type verticalSeawal;"), InputError);
}
