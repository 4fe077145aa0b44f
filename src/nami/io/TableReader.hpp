#pragma once
// Reading the project's tables ('#' comment lines, then whitespace-separated numbers),
// from a file or a pipe. Column names come from the last '#' line, before the data,
// that has one word per column (e.g. "# time G1 G2"). Every value must be finite (the
// solver never writes nan or inf; one read from a file would spread through every sum),
// and in a record in time (FirstColumn::Time) the first column must increase row by row.
#include <istream>
#include <string>
#include <vector>

namespace nami {

struct Table {
    std::vector<std::string> names;           // one per column ("c0", "c1"... if none)
    std::vector<std::vector<double>> columns; // columns[c][row]
    std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

enum class FirstColumn { Any, Time };

// 'source' names the input in messages ("stdin", a path). Throws InputError with the line.
Table readTable(std::istream& in, const std::string& source, FirstColumn first = FirstColumn::Any);

} // namespace nami
