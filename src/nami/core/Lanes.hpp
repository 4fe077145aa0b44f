#pragma once
// Lanes: doubles computed as one, as many as one of the CPU's vector registers holds (a GCC
// vector type: eight in an AVX-512 register, four in an AVX one, two in SSE2's), FloatLanes:
// as many floats (the single-precision interaction passes: half the register width for the
// same pairs, and cheaper square roots and divisions), and the few operations the pair loops
// need written so that one generic body serves a lane vector and a plain double or float
// alike: the pair terms and kernels are templates over the value type, so the scalar path
// (tails, tiny particle sets, rare terms) and the vector path compute the same formulas.
// Why not the compiler's own vectoriser: on the pair loops' short runs (20-60 candidates)
// its scalar remainder loops and per-loop reductions took more time than the vector body
// (measured: 1.3x over the scalar list where explicit lanes give about 2x).
// Why one register, not a fixed eight: a vector type wider than the CPU's registers is
// split by the compiler, and some of its operations (the selects and the comparisons that
// feed them) fall back to one lane at a time through memory: eight-double lanes on an AVX2
// machine (no AVX-512) made the dam break 4.3x slower than four (bench/README.md, sixteenth
// round). The lane count sets the order of the lane sums, so results differ to
// round-off between machines of different vector widths (as they do with and without FMA).
#include <cmath>
#include <cstring>
#include <immintrin.h>
#include <type_traits>
#include <utility>

namespace nami {

#if defined(__AVX512F__)
constexpr int laneCount = 8;
constexpr const char* laneInstructionSet = "AVX-512";
#elif defined(__AVX__)
constexpr int laneCount = 4;
constexpr const char* laneInstructionSet = "AVX";
#else
constexpr int laneCount = 2; // (SSE2: every x86-64)
constexpr const char* laneInstructionSet = "SSE2";
#endif
typedef double Lanes __attribute__((vector_size(laneCount * sizeof(double))));
typedef long long LaneMask __attribute__((vector_size(laneCount * sizeof(long long))));
// The same at any address of a double: for the loads and stores (a store through it may
// alias doubles only, where one through memcpy may alias anything, the pass's pointers among
// them, which the compiler then reloads after every store).
typedef double UnalignedLanes
    __attribute__((vector_size(laneCount * sizeof(double)), aligned(alignof(double))));

// As many floats as doubles (half a register), not a register's worth: the separations are
// taken in double first (differenceLanes), one block of doubles per block of floats; and
// the runs of candidates are short (~20 at h = 2 dx): sixteen-lane float blocks on AVX-512,
// more of their lanes empty, took 3 % longer (dam break dx 0.02, one core: 4.62-4.78 s
// against 4.77-4.91 s).
constexpr int floatLaneCount = laneCount;
typedef float FloatLanes __attribute__((vector_size(floatLaneCount * sizeof(float))));
typedef int FloatLaneMask __attribute__((vector_size(floatLaneCount * sizeof(int))));
typedef float UnalignedFloatLanes
    __attribute__((vector_size(floatLaneCount * sizeof(float)), aligned(alignof(float))));
// The most lanes of any lane type (how far a block may reach past a run).
constexpr int maxLaneCount = laneCount > floatLaneCount ? laneCount : floatLaneCount;

// Of a value type T (double, Lanes, float, FloatLanes): its scalar, its lane count.
template <class S, int Count> struct LaneTraitsOf {
    using Scalar = S;
    static constexpr int count = Count;
};
template <class T> struct LaneTraits;
template <> struct LaneTraits<double> : LaneTraitsOf<double, 1> {};
template <> struct LaneTraits<Lanes> : LaneTraitsOf<double, laneCount> {};
template <> struct LaneTraits<float> : LaneTraitsOf<float, 1> {};
template <> struct LaneTraits<FloatLanes> : LaneTraitsOf<float, floatLaneCount> {};
template <class T> using ScalarOf = typename LaneTraits<T>::Scalar;
template <class T> constexpr int lanesIn = LaneTraits<T>::count;
// The lane vector of a scalar type.
template <class S> using LanesOf = std::conditional_t<std::is_same_v<S, float>, FloatLanes, Lanes>;

// p[0 .. lanesIn<T>) (any alignment), or p[0] for a scalar; p of T's scalar type.
template <class T, class S> inline T loadLanes(const S* p) {
    static_assert(std::is_same_v<S, ScalarOf<T>>, "lanes load from their own scalar type");
    if constexpr (std::is_same_v<T, Lanes>)
        return *reinterpret_cast<const UnalignedLanes*>(p);
    else if constexpr (std::is_same_v<T, FloatLanes>)
        return *reinterpret_cast<const UnalignedFloatLanes*>(p);
    else
        return *p;
}

// v into p[0 .. lanes) (any alignment), or into p[0] for a scalar.
inline void storeLanes(double* p, double v) {
    *p = v;
}
inline void storeLanes(double* p, Lanes v) {
    *reinterpret_cast<UnalignedLanes*>(p) = v;
}
inline void storeLanes(float* p, float v) {
    *p = v;
}
inline void storeLanes(float* p, FloatLanes v) {
    *reinterpret_cast<UnalignedFloatLanes*>(p) = v;
}

// a - p[0 .. lanesIn<T>) (or a - p[0]), the differences taken in double and then rounded
// to T's scalar: the pair loops' separations, exact whatever the coordinates' size (a
// float position 30 m along a flume is only good to 2e-6 m).
template <class T> inline T differenceLanes(double a, const double* p) {
    if constexpr (std::is_same_v<T, FloatLanes>) {
        static_assert(floatLaneCount == laneCount, "one block of doubles per block of floats");
        return __builtin_convertvector(a - loadLanes<Lanes>(p), FloatLanes);
    } else {
        return T(a - loadLanes<std::conditional_t<std::is_same_v<T, float>, double, T>>(p));
    }
}

// v in every lane: one broadcast instruction, from the vector's initializer with v in each
// element (what the intrinsics' set1 do). (T{} + v was an addition, 0 + v, and then a
// broadcast; a loop storing v lane by lane GCC 12 made, for AVX-512's eight doubles, eight
// broadcasts each under a one-lane mask, ~16 instructions a value: with the dozen values a
// pair pass splats per particle, 10-15 % of the density pass on a Zen 4.)
template <class T, std::size_t... Lane>
inline T splatOf(ScalarOf<T> v, std::index_sequence<Lane...>) {
    return T{((void)Lane, v)...};
}
template <class T> inline T splat(ScalarOf<T> v) {
    if constexpr (lanesIn<T> == 1)
        return v;
    else
        return splatOf<T>(v, std::make_index_sequence<std::size_t(lanesIn<T>)>{});
}

// A value every block of a particle's pair loop uses, splat once per particle: as<T>(b) is the
// scalar for a scalar T, the lanes for lanes. (Splat inside the loop body, GCC keeps the
// scalar and splats it again before each run of candidates: some 12 broadcasts a run.)
template <class S> struct Broadcast {
    S value;
    std::conditional_t<std::is_same_v<S, float>, FloatLanes, Lanes> lanes;
    Broadcast(S v) : value(v), lanes(splat<decltype(lanes)>(v)) {}
};
template <class T, class S> inline T as(const Broadcast<S>& b) {
    if constexpr (lanesIn<T> == 1)
        return T(b.value);
    else
        return b.lanes;
}
// differenceLanes (above) from a splat value.
template <class T> inline T differenceLanes(const Broadcast<double>& a, const double* p) {
    if constexpr (std::is_same_v<T, FloatLanes>)
        return __builtin_convertvector(a.lanes - loadLanes<Lanes>(p), FloatLanes);
    else if constexpr (std::is_same_v<T, Lanes>)
        return a.lanes - loadLanes<Lanes>(p);
    else
        return T(a.value - *p);
}

// 0, 1, ..., lanesIn<T> - 1 (0 for a scalar).
template <class T> inline T laneIndex() {
    T v{};
    if constexpr (lanesIn < T >> 1)
        for (int l = 0; l < lanesIn<T>; ++l)
            v[l] = ScalarOf<T>(l);
    return v;
}

// Lane by lane: c ? a : b, for c a comparison of the same type's values.
inline double select(bool c, double a, double b) {
    return c ? a : b;
}
inline Lanes select(LaneMask c, Lanes a, Lanes b) {
    return c ? a : b;
}
inline float select(bool c, float a, float b) {
    return c ? a : b;
}
inline FloatLanes select(FloatLaneMask c, FloatLanes a, FloatLanes b) {
    return c ? a : b;
}

inline double maxLanes(double a, double b) {
    return a > b ? a : b;
}
// (Lanes and FloatLanes: the instructions, which are a > b ? a : b and a < b ? a : b exactly,
// NaNs and signed zeros alike, where GCC makes the selects a comparison and a blend, or an
// and with b = 0: two operations in the kernels' inner loops. AVX-512's through the masked
// form with every lane taken: the same instruction, where GCC 12's plain _mm512_max_pd
// passes an undefined vector that -Wmaybe-uninitialized reports at every use.)
inline Lanes maxLanes(Lanes a, Lanes b) {
#if defined(__AVX512F__)
    return Lanes(_mm512_mask_max_pd(__m512d(a), 0xff, __m512d(a), __m512d(b)));
#elif defined(__AVX__)
    return Lanes(_mm256_max_pd(__m256d(a), __m256d(b)));
#else
    return Lanes(_mm_max_pd(__m128d(a), __m128d(b)));
#endif
}
inline float maxLanes(float a, float b) {
    return a > b ? a : b;
}
inline FloatLanes maxLanes(FloatLanes a, FloatLanes b) {
#if defined(__AVX512F__)
    return FloatLanes(_mm256_max_ps(__m256(a), __m256(b)));
#elif defined(__AVX__)
    return FloatLanes(_mm_max_ps(__m128(a), __m128(b)));
#else
    return a > b ? a : b; // (two floats: half an SSE register)
#endif
}

inline double minLanes(double a, double b) {
    return a < b ? a : b;
}
inline Lanes minLanes(Lanes a, Lanes b) {
#if defined(__AVX512F__)
    return Lanes(_mm512_mask_min_pd(__m512d(a), 0xff, __m512d(a), __m512d(b)));
#elif defined(__AVX__)
    return Lanes(_mm256_min_pd(__m256d(a), __m256d(b)));
#else
    return Lanes(_mm_min_pd(__m128d(a), __m128d(b)));
#endif
}
inline float minLanes(float a, float b) {
    return a < b ? a : b;
}
inline FloatLanes minLanes(FloatLanes a, FloatLanes b) {
#if defined(__AVX512F__)
    return FloatLanes(_mm256_min_ps(__m256(a), __m256(b)));
#elif defined(__AVX__)
    return FloatLanes(_mm_min_ps(__m128(a), __m128(b)));
#else
    return a < b ? a : b; // (two floats: half an SSE register)
#endif
}
// The smallest lane.
template <class T> inline ScalarOf<T> smallestLane(T x) {
    ScalarOf<T> s = x[0];
    for (int l = 1; l < lanesIn<T>; ++l)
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
inline float sqrtLanes(float x) {
    return std::sqrt(x);
}
inline FloatLanes sqrtLanes(FloatLanes x) {
    FloatLanes r = x;
    for (int l = 0; l < floatLaneCount; ++l)
        r[l] = std::sqrt(x[l]);
    return r;
}

// The sum of the lanes in a fixed tree, halves added, then their halves (the order depends on
// the lane count alone). (In lane order, one addition after the other, a particle's three to
// five sums at the end of a pair pass were a chain of 7 dependent additions each on AVX-512:
// ~12 % of the density pass's samples on a Zen 4; the tree takes 3.)
inline double sumLanes(double x) {
    return x;
}
inline double sumLanes(Lanes x) {
    for (int half = laneCount / 2; half >= 1; half /= 2) {
        const Lanes y = x;
        for (int l = 0; l < half; ++l)
            x[l] += y[l + half];
    }
    return x[0];
}
// (single-precision lanes: the last two added in double)
inline double sumLanes(float x) {
    return x;
}
inline double sumLanes(FloatLanes x) { // (halves added, then their halves: a fixed tree)
    for (int half = floatLaneCount / 2; half >= 2; half /= 2) {
        const FloatLanes y = x;
        for (int l = 0; l < half; ++l)
            x[l] += y[l + half];
    }
    return double(x[0]) + double(x[1]);
}

} // namespace nami
