#pragma once
// CellList: particles binned into square cells of side >= the kernel radius, so every
// neighbour of a particle lies in its own or the 8 surrounding cells.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nami {

class CellList {
public:
    void build(const std::vector<double>& x, const std::vector<double>& z, double cellSize);

    int nx() const { return nx_; }
    int nz() const { return nz_; }
    int cellOf(double px, double pz) const;
    void cellCoords(double px, double pz, int& ix, int& iz) const;
    // Particles of cell c: sorted()[cellStart()[c] .. cellStart()[c+1]).
    const std::vector<int>& cellStart() const { return cellStart_; }
    const std::vector<int>& sorted() const { return sorted_; }

private:
    double x0_ = 0, z0_ = 0, invSize_ = 1;
    int nx_ = 0, nz_ = 0;
    std::vector<int> cellStart_, sorted_, cellIndex_;
};

// NeighbourList: for each particle, the particles within 'radius' (compressed rows).
// Pairs between two non-fluid particles are left out: no physics needs them.
// Each row lists its neighbours cell by cell (cells in index order) and, within a cell, in
// memory order: a fixed function of the positions and of the particles' order in memory,
// whatever the thread count (Simulation keeps memory in (cell, id) order, see there).
class NeighbourList {
public:
    void build(const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type, double radius);
    // Neighbours of i: list()[start()[i] .. start()[i+1]).
    const std::vector<int>& start() const { return start_; }
    const std::vector<int>& list() const { return list_; }
    std::size_t pairCount() const { return list_.size(); }
    const CellList& cells() const { return cells_; }

private:
    CellList cells_;
    std::vector<int> start_, list_;
};

} // namespace nami
