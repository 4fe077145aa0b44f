// Neighbour search: the cell-linked list finds exactly the pairs brute force finds.
#include "nami/neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace nami;

TEST(CellList, ParticlesAtCellCentresLandInTheirCells) {
    std::vector<double> x, z;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 3; ++j)
            x.push_back(0.5 + i), z.push_back(0.5 + j);
    CellList c;
    c.build(x, z, 1.0);
    EXPECT_EQ(c.nx(), 5);
    EXPECT_EQ(c.nz(), 3);
    for (int cell = 0; cell < 15; ++cell)
        EXPECT_EQ(c.cellStart()[cell + 1] - c.cellStart()[cell], 1);
    // Numbered down the shorter side first: (ix, iz) -> ix * 3 + iz.
    for (std::size_t k = 0; k < x.size(); ++k)
        EXPECT_EQ(c.cellOf(x[k], z[k]), int(x[k]) * 3 + int(z[k]));
    // The 3 x 3 cells around (2, 1) are three runs of three consecutive cells.
    int first[3], last[3];
    ASSERT_EQ(c.stencilRuns(2, 1, first, last), 3);
    for (int r = 0; r < 3; ++r)
    {
        EXPECT_EQ(first[r], 3 * (1 + r));
        EXPECT_EQ(last[r], 3 * (1 + r) + 3);
    }
}

TEST(NeighbourList, EqualsBruteForceOnRandomSets) {
    std::mt19937 rng(12345);
    for (int trial = 0; trial < 5; ++trial) {
        const int n = 500 + 300 * trial;
        std::uniform_real_distribution<double> ux(-1.0, 2.0 + trial), uz(0.0, 1.5);
        std::vector<double> x(n), z(n);
        std::vector<int> type(n);
        for (int i = 0; i < n; ++i)
            x[i] = ux(rng), z[i] = uz(rng), type[i] = (i % 4 == 0) ? 1 : 0;
        const double radius = 0.06 + 0.02 * trial;
        NeighbourList nl;
        EXPECT_THROW(nl.build(x, z, type, radius), std::logic_error) << "not in cell order";
        // Into cell order, as the solver keeps memory (tall sets: rows of cells, too).
        if (trial % 2) std::swap(x, z);
        CellList cells;
        cells.build(x, z, radius);
        std::vector<double> xs, zs;
        std::vector<int> ts;
        for (const int k : cells.sorted())
            xs.push_back(x[k]), zs.push_back(z[k]), ts.push_back(type[k]);
        x = xs, z = zs, type = ts;
        nl.build(x, z, type, radius);
        for (int i = 0; i < n; ++i) {
            std::set<int> found;
            std::size_t count = 0;
            for (int k = nl.start()[i]; k < nl.start()[i + 1]; ++k)
                found.insert(i + nl.offsets()[std::size_t(k)]), ++count;
            std::set<int> brute;
            for (int j = 0; j < n; ++j) {
                if (j == i || (type[i] != 0 && type[j] != 0)) continue;
                if ((x[i] - x[j]) * (x[i] - x[j]) + (z[i] - z[j]) * (z[i] - z[j]) < radius * radius)
                    brute.insert(j);
            }
            ASSERT_EQ(found, brute) << "particle " << i << " trial " << trial;
            ASSERT_EQ(found.size(), count) << "duplicates";
        }
    }
}

// A dense set (about 150 particles per cell, 470 neighbours per row) lists exactly the
// brute-force pairs too.
TEST(NeighbourList, DenseSetsListEveryPair) {
    std::mt19937 rng(777);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 15000;
    const double radius = 0.1;
    std::vector<double> x(n), z(n);
    for (int i = 0; i < n; ++i)
        x[i] = u(rng), z[i] = u(rng);
    CellList cells;
    cells.build(x, z, radius);
    std::vector<double> xs, zs;
    for (const int k : cells.sorted())
        xs.push_back(x[k]), zs.push_back(z[k]);
    const std::vector<int> type(n, 0);
    NeighbourList nl;
    nl.build(xs, zs, type, radius);
    std::size_t pairs = 0;
    for (int i = 0; i < n; ++i) {
        std::vector<int> found;
        for (int k = nl.start()[i]; k < nl.start()[i + 1]; ++k)
            found.push_back(i + nl.offsets()[std::size_t(k)]);
        pairs += found.size();
        if (i % 97) continue; // brute force on a sample of rows
        std::vector<int> brute;
        for (int j = 0; j < n; ++j)
            if (j != i && (xs[i] - xs[j]) * (xs[i] - xs[j]) + (zs[i] - zs[j]) * (zs[i] - zs[j]) <
                              radius * radius)
                brute.push_back(j);
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, brute) << "particle " << i;
    }
    EXPECT_EQ(pairs, nl.pairCount());
    EXPECT_GT(pairs, std::size_t(n) * 400); // about pi r^2 n = 471 per row
}
