#pragma once
// Lanes: eight doubles computed as one (a GCC vector type: AVX-512 registers where the CPU
// has them, two or four narrower ones otherwise), and the few operations the pair loops
// need written so that one generic body serves a lane vector and a plain double alike:
// the pair terms and kernels are templates over the value type, so the scalar path (tails,
// tiny particle sets, rare terms) and the vector path compute the same formulas.
// Why not the compiler's own vectoriser: on the pair loops' short runs (20-60 candidates)
// its scalar remainder loops and per-loop reductions took more time than the vector body
// (measured: 1.3x over the scalar list where explicit lanes give about 2x).
#include <cmath>
#include <cstring>

namespace nami {

constexpr int laneCount = 8;
typedef double Lanes __attribute__((vector_size(laneCount * sizeof(double))));
typedef long long LaneMask __attribute__((vector_size(laneCount * sizeof(long long))));
// The same at any address of a double: for the loads and stores (a store through it may
// alias doubles only, where one through memcpy may alias anything, the pass's pointers among
// them, which the compiler then reloads after every store).
typedef double UnalignedLanes
    __attribute__((vector_size(laneCount * sizeof(double)), aligned(alignof(double))));

// p[0 .. laneCount) (any alignment), or p[0] for a double.
template <class T> inline T loadLanes(const double* p);
template <> inline double loadLanes<double>(const double* p) {
    return *p;
}
template <> inline Lanes loadLanes<Lanes>(const double* p) {
    return *reinterpret_cast<const UnalignedLanes*>(p);
}

// v into p[0 .. laneCount) (any alignment), or into p[0] for a double.
inline void storeLanes(double* p, double v) {
    *p = v;
}
inline void storeLanes(double* p, Lanes v) {
    *reinterpret_cast<UnalignedLanes*>(p) = v;
}

// v in every lane.
template <class T> inline T splat(double v) {
    return T{} + v;
}
template <> inline double splat<double>(double v) {
    return v;
}

// 0, 1, ..., laneCount - 1 (0 for a double).
template <class T> inline T laneIndex() {
    Lanes v{};
    for (int l = 0; l < laneCount; ++l)
        v[l] = l;
    return v;
}
template <> inline double laneIndex<double>() {
    return 0;
}

// Lane by lane: c ? a : b, for c a comparison of the same type's values.
inline double select(bool c, double a, double b) {
    return c ? a : b;
}
inline Lanes select(LaneMask c, Lanes a, Lanes b) {
    return c ? a : b;
}

inline double maxLanes(double a, double b) {
    return a > b ? a : b;
}
inline Lanes maxLanes(Lanes a, Lanes b) {
    return a > b ? a : b;
}

inline double minLanes(double a, double b) {
    return a < b ? a : b;
}
inline Lanes minLanes(Lanes a, Lanes b) {
    return a < b ? a : b;
}
// The smallest lane.
inline double smallestLane(Lanes x) {
    double s = x[0];
    for (int l = 1; l < laneCount; ++l)
        s = s < x[l] ? s : x[l];
    return s;
}

inline double sqrtLanes(double x) {
    return std::sqrt(x);
}
inline Lanes sqrtLanes(Lanes x) {
    Lanes r = x;
    for (int l = 0; l < laneCount; ++l) // the compiler makes it vector square roots
        r[l] = std::sqrt(x[l]);
    return r;
}

// The sum of the lanes, in lane order (a fixed order: the result does not depend on the
// instruction set).
inline double sumLanes(double x) {
    return x;
}
inline double sumLanes(Lanes x) {
    double s = 0;
    for (int l = 0; l < laneCount; ++l)
        s += x[l];
    return s;
}

} // namespace nami
