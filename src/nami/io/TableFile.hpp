#pragma once
// Tables of results (postProcessing/<name>/<startTime>/<file>.dat, or stdout):
// "# " header lines, then whitespace-separated rows. Flushed row by row (one write per
// row) so a crash loses at most the row being written. The file is created at the first
// row, not before: a run that fails its input checks leaves no file behind or truncated.
#include <cstdio>
#include <string>
#include <vector>

namespace nami {

class TableFile {
public:
    // The file (and its folders) is created, truncating an older one, at the first row.
    explicit TableFile(const std::string& path);
    ~TableFile();
    TableFile(const TableFile&) = delete;
    TableFile& operator=(const TableFile&) = delete;

    void comment(const std::string& line);
    void row(const std::vector<double>& values);
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::string pending_; // header lines written before the file is opened
    void open();
};

// "%.10g"-style formatting used in every table, so post utilities reproduce it exactly.
std::string formatRow(const std::vector<double>& values);

// postProcessing/<name>/<startTime>/<file>
std::string postProcessingPath(const std::string& caseDir, const std::string& name,
                               double startTime, const std::string& file);

} // namespace nami
