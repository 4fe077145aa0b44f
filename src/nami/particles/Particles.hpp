#pragma once
// Particles: structure-of-arrays storage of one particle set (fluid and wall particles).
// Positions and velocities in double; x along the flume, z up (VTK point (x, 0, z)).
#include "nami/core/ThreadTeam.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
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
    const std::size_t n = order.size();
    for (const std::vector<double>* v : reals) // (each array's storage takes the next one)
        if (v->size() < n) throw std::logic_error("reorderArrays: an array shorter than the order");
    scratch.reals.resize(n);
    if (ints) scratch.ints.resize(n);
    if (ids) scratch.ids.resize(n);
    // Array k is gathered into the storage array k - 1 had (the scratch for the first), once
    // every thread is done reading that: one barrier per array; the vectors take their new
    // storage after the run (swaps along the chain).
    std::vector<const double*> from(reals.size());
    std::vector<double*> into(reals.size());
    for (std::size_t k = 0; k < reals.size(); ++k)
        from[k] = reals[k]->data(), into[k] = k == 0 ? scratch.reals.data() : reals[k - 1]->data();
    ThreadTeam& team = ThreadTeam::shared();
    team.run([&](int t, int threads) {
        const auto [begin, end] = equalChunk(long(n), t, threads);
        auto gather = [&](const auto* source, auto* target) {
            for (long k = begin; k < end; ++k)
                target[k] = source[order[std::size_t(k)]];
        };
        for (std::size_t k = 0; k < reals.size(); ++k) {
            if (k > 0) team.barrier(); // (array k - 1 read by all: its storage is free)
            gather(from[k], into[k]);
        }
        if (ints) gather(ints->data(), scratch.ints.data());
        if (ids) gather(ids->data(), scratch.ids.data());
    });
    for (std::vector<double>* v : reals) // (each takes its gathered storage, of size >= n)
        v->swap(scratch.reals), v->resize(n);
    if (ints) ints->swap(scratch.ints), ints->resize(n);
    if (ids) ids->swap(scratch.ids), ids->resize(n);
}

} // namespace nami
