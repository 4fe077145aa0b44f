// RestartState (<T>/uniform/time): what it writes reads back exactly (a restarted run goes
// on as the uninterrupted one would), a file written before a field was kept still reads,
// and a ledger that cannot hold is refused, naming the keyword.
#include "nami/core/InputError.hpp"
#include "nami/solver/RestartState.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace nami;

namespace {
std::string freshDir(const char* name) {
    const auto dir = std::filesystem::temp_directory_path() / name / "1.25";
    std::filesystem::remove_all(dir.parent_path());
    std::filesystem::create_directories(dir);
    return dir.string();
}
// Writes a state with this ledger into dir, then edits its file: 'pattern' -> 'replacement'.
// Returns the file's new text.
std::string writeEdited(const std::string& dir, std::size_t removedOther, std::size_t overWalls,
                        const char* pattern, const char* replacement) {
    RestartState s;
    s.initialFluid = 800, s.removedOther = removedOther, s.removedOverWalls = overWalls;
    writeRestartState(dir, s);
    const std::string path = dir + "/uniform/time";
    std::stringstream was;
    was << std::ifstream(path).rdbuf();
    const std::string edited = std::regex_replace(was.str(), std::regex(pattern), replacement);
    std::ofstream(path) << edited;
    return edited;
}
} // namespace

TEST(RestartState, WritesAndReadsBackTheLedgerAndTimeExactly) {
    const std::string dir = freshDir("nami_restart_roundtrip");
    RestartState s;
    s.time = 1.25 + 1e-13, s.step = 123456, s.maxAcceleration = 9.81 / 3;
    s.initialFluid = 1600, s.overtopped = 7, s.removedOther = 49, s.removedOverWalls = 44;
    writeRestartState(dir, s);
    RestartState r;
    ASSERT_TRUE(readRestartState(dir, r));
    EXPECT_EQ(r.time, s.time);
    EXPECT_EQ(r.step, s.step);
    EXPECT_EQ(r.maxAcceleration, s.maxAcceleration);
    EXPECT_EQ(r.initialFluid, 1600u);
    EXPECT_EQ(r.overtopped, 7u);
    EXPECT_EQ(r.removedOther, 49u);
    EXPECT_EQ(r.removedOverWalls, 44u);
}

TEST(RestartState, AFileWithoutTheOverWallsCountReadsItAsNone) {
    const std::string dir = freshDir("nami_restart_old");
    const std::string old = writeEdited(dir, 5, 5, " *removedOverWalls [0-9]+;\n", "");
    ASSERT_EQ(old.find("removedOverWalls"), std::string::npos);
    RestartState r;
    ASSERT_TRUE(readRestartState(dir, r));
    EXPECT_EQ(r.removedOther, 5u);
    EXPECT_EQ(r.removedOverWalls, 0u);
}

TEST(RestartState, MoreOverTheWallsThanRemovedIsRefused) {
    const std::string dir = freshDir("nami_restart_bad");
    const std::string bad = writeEdited(dir, 3, 3, "removedOverWalls 3;", "removedOverWalls 4;");
    ASSERT_NE(bad.find("removedOverWalls 4;"), std::string::npos);
    RestartState r;
    try {
        readRestartState(dir, r);
        FAIL() << "a ledger with 4 of 3 removed over the walls was read";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("removedOverWalls"), std::string::npos) << m;
        EXPECT_NE(m.find("uniform/time"), std::string::npos) << m;
    }
}
