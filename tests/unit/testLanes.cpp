// Lanes: the vector operations the pair loops are built from give, lane by lane, what the
// scalar operations give (max, min and splat bit for bit, NaNs and signed zeros included),
// and the kernels on lanes what they give on scalars.
#include "nami/core/Lanes.hpp"
#include "nami/kernels/Kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace nami;

namespace {
template <class S> bool sameBits(S a, S b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
// Pairs of values that tell max / min from a select's other orderings apart.
template <class S> std::vector<S> awkwardValues() {
    const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
    return {S(0), S(-0.0), S(1), S(-1), S(0.5), nan, inf, -inf, S(1e-30), S(-3.25)};
}
template <class S> void expectMaxMinAreTheSelects() {
    using V = LanesOf<S>;
    const std::vector<S> values = awkwardValues<S>();
    for (S a : values)
        for (std::size_t k = 0; k < values.size(); k += lanesIn<V>) {
            V va = splat<V>(a), vb{};
            for (int l = 0; l < lanesIn<V>; ++l)
                vb[l] = values[(k + std::size_t(l)) % values.size()];
            const V mx = maxLanes(va, vb), mn = minLanes(va, vb);
            for (int l = 0; l < lanesIn<V>; ++l) {
                const S b = vb[l];
                EXPECT_TRUE(sameBits(S(mx[l]), a > b ? a : b)) << a << " max " << b;
                EXPECT_TRUE(sameBits(S(mn[l]), a < b ? a : b)) << a << " min " << b;
                EXPECT_TRUE(sameBits(S(mx[l]), maxLanes(a, b))) << a << " max " << b;
                EXPECT_TRUE(sameBits(S(mn[l]), minLanes(a, b))) << a << " min " << b;
            }
        }
}
} // namespace

TEST(Lanes, MaxAndMinAreTheSelectsLaneByLane) {
    expectMaxMinAreTheSelects<double>();
    expectMaxMinAreTheSelects<float>();
}

TEST(Lanes, SplatKeepsTheSignOfZero) {
    const Lanes z = splat<Lanes>(-0.0);
    for (int l = 0; l < laneCount; ++l)
        EXPECT_TRUE(std::signbit(z[l]));
    const Broadcast<double> b = -0.0;
    EXPECT_TRUE(std::signbit(as<Lanes>(b)[0]));
    EXPECT_TRUE(std::signbit(as<double>(b)));
}

// Every kernel's value and gradient shape, on a lane vector, equal its scalar formula's in
// every lane to round-off (the compiler may fuse a multiply and an add in one path and not
// in the other; the cubic spline's shape, a difference over r, cancels near r = 0), over
// the support and past it: zero past it, exactly.
TEST(Lanes, KernelsOnLanesEqualTheScalarKernels) {
    for (const char* name : {"cubicSpline", "wendlandC2", "quinticSpline"}) {
        const double h = 0.037;
        std::visit(
            [&](const auto& k) {
                const double R = k.radius();
                const double wScale = k.W(0.0), gScale = std::fabs(k.gradShape(0.1 * R));
                for (double r0 = 0; r0 < 1.2 * R; r0 += 0.013 * R) {
                    Lanes r{};
                    for (int l = 0; l < laneCount; ++l)
                        r[l] = r0 + 0.0031 * R * l;
                    const Lanes w = k.W(r), g = k.gradShape(r);
                    for (int l = 0; l < laneCount; ++l) {
                        const double gs = k.gradShape(r[l]);
                        EXPECT_NEAR(w[l], k.W(r[l]), 1e-14 * wScale)
                            << name << " W at r/R " << r[l] / R;
                        EXPECT_NEAR(g[l], gs, 1e-14 * gScale + 1e-13 * std::fabs(gs))
                            << name << " gradShape at r/R " << r[l] / R;
                        if (r[l] >= R) {
                            EXPECT_TRUE(w[l] == 0 && g[l] == 0) << name;
                        }
                    }
                }
            },
            makeKernel(name, h));
    }
}
