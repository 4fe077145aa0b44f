#pragma once
// NeighbourOrigin: the positions the neighbour list was last built from, by particle id
// (<T>/uniform/neighbourOrigin). The list's rows (which pairs, within the skin, and in what
// order) follow from those positions, and every sum over neighbours is taken in row order:
// a run restarted from a time folder rebuilds the list from them, so it continues bit for
// bit as the uninterrupted run, whenever the folder was written (a scheduled write, a
// signal, a writeNow request). Binary (exact): a text line
//   NamiSPH neighbourOrigin 2 <count>
// then <count> records of (double x, double z) in this machine's byte order, one per
// particle in ascending id order (the order of particles.vtu beside it). A count of 0 says
// the list was to be rebuilt from the particles' own positions.
#include <cstdint>
#include <string>
#include <vector>

namespace nami {

struct NeighbourOrigin {
    std::vector<double> x, z; // in ascending id order
    std::size_t size() const { return x.size(); }
};

// Written atomically into <timeDir>/uniform/.
void writeNeighbourOrigin(const std::string& timeDir, const NeighbourOrigin& origin);

// False when the folder has none; throws InputError naming the file when it is damaged.
bool readNeighbourOrigin(const std::string& timeDir, NeighbourOrigin& origin);

} // namespace nami
