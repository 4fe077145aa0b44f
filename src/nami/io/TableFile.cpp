#include "nami/io/TableFile.hpp"

#include "nami/core/TimeDirectories.hpp"

#include <filesystem>
#include <stdexcept>

namespace nami {

TableFile::TableFile(const std::string& path) : path_(path) {}

void TableFile::open() {
    const auto parent = std::filesystem::path(path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    file_ = std::fopen(path_.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot open '" + path_ + "' for writing");
    std::fputs(pending_.c_str(), file_);
    pending_.clear();
}

TableFile::~TableFile() {
    if (file_) std::fclose(file_);
}

void TableFile::comment(const std::string& line) {
    const std::string text = "# " + line + "\n";
    if (!file_) {
        pending_ += text;
        return;
    }
    std::fputs(text.c_str(), file_);
    std::fflush(file_);
}

void TableFile::row(const std::vector<double>& values) {
    if (!file_) open();
    std::fputs((formatRow(values) + "\n").c_str(), file_);
    std::fflush(file_);
}

std::string formatRow(const std::vector<double>& values) {
    std::string s;
    char buf[32];
    for (size_t i = 0; i < values.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.10g", values[i]);
        if (i) s += '\t';
        s += buf;
    }
    return s;
}

std::string postProcessingPath(const std::string& caseDir, const std::string& name,
                               double startTime, const std::string& file) {
    return caseDir + "/postProcessing/" + name + "/" + timeName(startTime) + "/" + file;
}

} // namespace nami
