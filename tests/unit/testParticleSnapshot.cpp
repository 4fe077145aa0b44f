// The last good state's compact copy: positions, types and ids exactly, the rest to
// single precision (relative 6e-8).
#include "nami/particles/ParticleSnapshot.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

TEST(ParticleSnapshot, KeepsPositionsTypesAndIdsExactlyTheRestToFloat) {
    Particles pa;
    for (int i = 0; i < 50; ++i) {
        pa.add(60.0 + 1e-9 * i + 0.1 * i, 0.3 + 1e-3 * i, 0.4 + 1e-4 * i, 1000.0 + 0.01 * i,
               i % 3 == 0 ? ParticleType::Wall : ParticleType::Fluid);
        pa.vx.back() = 0.123456789 * i, pa.vz.back() = -0.987654321 * i, pa.p.back() = 2943.21 * i;
        pa.id.back() = 1000 + 7 * i;
    }
    const Particles back = ParticleSnapshot(pa).restore();
    ASSERT_EQ(back.size(), pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
        EXPECT_EQ(back.x[i], pa.x[i]); // 60 m + 1e-9 m: double, not float
        EXPECT_EQ(back.z[i], pa.z[i]);
        EXPECT_EQ(back.type[i], pa.type[i]);
        EXPECT_EQ(back.id[i], pa.id[i]);
        for (const auto& [a, b] : {std::pair{back.vx[i], pa.vx[i]}, {back.vz[i], pa.vz[i]},
                                    {back.rho[i], pa.rho[i]}, {back.p[i], pa.p[i]},
                                    {back.m[i], pa.m[i]}})
            EXPECT_LE(std::abs(a - b), 6e-8 * std::abs(b));
    }
}
