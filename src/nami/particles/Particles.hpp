#pragma once
// Particles: structure-of-arrays storage of one particle set (fluid and wall particles).
// Positions and velocities in double; x along the flume, z up (VTK point (x, 0, z)).
#include "nami/core/ThreadTeam.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nami {

enum class ParticleType : int {
    Fluid = 0,
    Wall = 1,   // fixed boundary particle
    Paddle = 2, // moving boundary particle (wavemaker)
};

// The scratch arrays of a reordering, kept by a caller that reorders often (the solver, at
// every rebuild of its cells): a fresh block of 64 kB or more comes from the system
// (MemoryPolicy) as fresh pages, and their page faults run serially (dam break, 24,032
// particles, 2 threads: 131,695 page faults in 3,617 steps, nearly all at the rebuilds).
struct PermuteScratch {
    std::vector<double> reals;
    std::vector<int> ints;
    std::vector<std::int64_t> ids;
    void release() {
        std::vector<double>().swap(reals);
        std::vector<int>().swap(ints);
        std::vector<std::int64_t>().swap(ids);
    }
};

struct Particles {
    std::vector<double> x, z;   // position [m]
    std::vector<double> vx, vz; // velocity [m/s]
    std::vector<double> rho;    // density [kg/m^3]
    std::vector<double> p;      // pressure [Pa]
    std::vector<double> m;      // mass per unit width [kg/m]
    std::vector<int> type;      // ParticleType
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }
    void resize(std::size_t n);
    void reserve(std::size_t n);
    void add(double px, double pz, double mass, double density, ParticleType t);
    bool isFluid(std::size_t i) const { return type[i] == int(ParticleType::Fluid); }
    std::size_t count(ParticleType t) const;
    // Reorders every array by 'order' (new index k holds old particle order[k]); an
    // order listing only some particles keeps just those (compaction).
    void permute(const std::vector<std::size_t>& order);
    // The same through scratch arrays the caller keeps (see PermuteScratch).
    // 'alongside': arrays kept beside the particles' (one value per particle, or as many as
    // 'order' lists), reordered with them.
    void permute(const std::vector<std::size_t>& order, PermuteScratch& scratch,
                 const std::vector<std::vector<double>*>& alongside = {});
    void permute(const std::vector<int>& order, PermuteScratch& scratch,
                 const std::vector<std::vector<double>*>& alongside = {});
    // The indices in ascending id order: the order of the particle files a time folder
    // holds, whatever the order in memory.
    std::vector<std::size_t> idOrder() const;
};

// Each array v of 'reals', 'ints', 'ids': v[k] = (old) v[order[k]], gathered through the
// scratch array of its type, which then holds v's old storage for the next array of that
// type: one allocation per type and reordering, not one per array (a fresh block is fresh
// pages, and page faults serialise the threads). All in one run of the team: each thread
// gathers its chunk of an array, then the array takes the gathered storage, array after
// array (a rebuild reorders a dozen or more arrays; serially, below 8,192 particles, the
// worker waited while the main thread gathered them alone, from memory the worker's core
// had last written).
template <class Index>
void reorderArrays(const std::vector<Index>& order, PermuteScratch& scratch,
                   const std::vector<std::vector<double>*>& reals, std::vector<int>* ints,
                   std::vector<std::int64_t>* ids) {
    const long n = long(order.size());
    scratch.reals.resize(std::size_t(n));
    if (ints) scratch.ints.resize(std::size_t(n));
    if (ids) scratch.ids.resize(std::size_t(n));
    ThreadTeam& team = ThreadTeam::shared();
    team.run([&](int t, int threads) {
        const auto [begin, end] = equalChunk(n, t, threads);
        auto gather = [&](auto& v, auto& into) {
            for (long k = begin; k < end; ++k)
                into[std::size_t(k)] = v[std::size_t(order[std::size_t(k)])];
            team.barrier();
            if (t == 0) v.swap(into), into.resize(std::size_t(n)); // (old storage, >= n)
            team.barrier();
        };
        for (std::vector<double>* v : reals)
            gather(*v, scratch.reals);
        if (ints) gather(*ints, scratch.ints);
        if (ids) gather(*ids, scratch.ids);
    });
}

} // namespace nami
