// NeighbourOrigin: the positions a restart rebuilds its neighbour list from read back bit
// for bit, and a damaged file is named, not half-read.
#include "nami/core/InputError.hpp"
#include "nami/solver/NeighbourOrigin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace nami;

namespace {
std::string freshDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("nami_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}
} // namespace

TEST(NeighbourOrigin, RoundTripIsExact) {
    const std::string dir = freshDir("neighbourOrigin_roundTrip");
    NeighbourOrigin o;
    for (int i = 0; i < 100; ++i) {
        o.x.push_back(std::nextafter(0.1 * i, 1e9)); // digits a text format would round
        o.z.push_back(-1.0 / (i + 3));
    }
    writeNeighbourOrigin(dir, o);
    NeighbourOrigin back;
    ASSERT_TRUE(readNeighbourOrigin(dir, back));
    EXPECT_EQ(back.x, o.x); // exact: bit for bit
    EXPECT_EQ(back.z, o.z);

    writeNeighbourOrigin(dir, NeighbourOrigin{}); // empty: rebuild from the positions
    ASSERT_TRUE(readNeighbourOrigin(dir, back));
    EXPECT_EQ(back.size(), 0u);
    EXPECT_FALSE(readNeighbourOrigin(freshDir("neighbourOrigin_none"), back));
}

TEST(NeighbourOrigin, DamagedFileIsNamed) {
    const std::string dir = freshDir("neighbourOrigin_damaged");
    NeighbourOrigin o;
    o.x = {0.1, 0.2, 0.3}, o.z = {1, 2, 3};
    writeNeighbourOrigin(dir, o);
    const std::string path = dir + "/uniform/neighbourOrigin";
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5); // truncated
    NeighbourOrigin back;
    try {
        readNeighbourOrigin(dir, back);
        FAIL() << "a truncated file was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
    std::ofstream(path) << "particles 3\n";
    try {
        readNeighbourOrigin(dir, back);
        FAIL() << "a foreign file was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ":1:"), std::string::npos) << e.what();
    }
}
