#pragma once
// Running a tutorial as a test: copy it to a scratch folder, change keywords
// (resolution, end time, scheme) the way a user would edit the files, generate, solve.
#include "nami/core/TimeDirectories.hpp"
#include "nami/geometry/GenerateCase.hpp"
#include "nami/measurement/DamBreakComparison.hpp"
#include "nami/solver/TimeLoop.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace test {

struct Edit {
    std::string file, keyword, value;
};

// Replaces the value of the first line "keyword value;" in file (appends if absent);
// an empty value removes the entry.
inline void setKeyword(const std::string& path, const std::string& keyword,
                       const std::string& value) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::regex line("(^|\\n)([ \\t]*" + keyword + ")[ \\t]+[^;\\n]*;");
    std::smatch m;
    if (std::regex_search(text, m, line)) {
        text = m.prefix().str() + m[1].str() +
               (value.empty() ? std::string() : m[2].str() + " " + value + ";") + m.suffix().str();
    } else if (!value.empty()) {
        text += "\n" + keyword + " " + value + ";\n";
    }
    std::ofstream(path) << text;
}

inline std::string prepareCase(const std::string& tutorial, const std::string& runName,
                               const std::vector<Edit>& edits) {
    namespace fs = std::filesystem;
    const fs::path src = fs::path(NAMI_SOURCE_DIR) / "tutorials" / tutorial;
    const fs::path dst = fs::current_path() / "physicsRuns" / runName;
    fs::remove_all(dst);
    fs::create_directories(dst.parent_path());
    fs::copy(src, dst, fs::copy_options::recursive);
    for (const auto& e : edits)
        setKeyword((dst / e.file).string(), e.keyword, e.value);
    return dst.string();
}

inline std::string runTutorial(const std::string& tutorial, const std::string& runName,
                               const std::vector<Edit>& edits) {
    const std::string dir = prepareCase(tutorial, runName, edits);
    nami::generateCase(dir);
    nami::runCase(dir);
    return dir;
}

// tutorials/waveFlume cut to 10.8 m (3.5 wavelengths, absorbed over the last one) with
// the gauges beyond it removed, plus 'more' edits.
inline std::vector<Edit> shortWaveFlume(std::vector<Edit> more) {
    std::vector<Edit> e = {{"constant/geometryDict", "max", "(10.8 0.8)"},
                           {"constant/waveProperties", "xStart", "7.7"},
                           {"constant/waveProperties", "xEnd", "10.8"}};
    for (const char* g : {"G4", "G5", "G6", "G7", "G8"})
        e.push_back({"system/controlDict", g, ""});
    e.insert(e.end(), more.begin(), more.end());
    return e;
}

inline nami::Series column(const std::string& table, int c) {
    return nami::readTableColumns(table, 0, c);
}

} // namespace test
