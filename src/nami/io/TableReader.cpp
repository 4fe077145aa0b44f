#include "nami/io/TableReader.hpp"

#include "nami/core/InputError.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace nami {

Table readTable(std::istream& in, const std::string& source, FirstColumn firstColumn) {
    Table t;
    std::vector<std::vector<std::string>> headers;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos) continue;
        if (line[first] == '#') {
            if (t.columns.empty()) {
                std::istringstream ss(line.substr(first + 1));
                std::vector<std::string> words;
                for (std::string w; ss >> w;)
                    words.push_back(w);
                headers.push_back(words);
            }
            continue;
        }
        std::istringstream ss(line);
        std::vector<double> row;
        for (std::string w; ss >> w;) {
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end != w.c_str() + w.size())
                throw InputError(located(source, lineNo, "expected a number, got '" + w + "'"));
            if (!std::isfinite(v))
                throw InputError(located(source, lineNo, "'" + w + "' is not a finite number"));
            row.push_back(v);
        }
        if (t.columns.empty()) t.columns.resize(row.size());
        if (row.size() != t.columns.size())
            throw InputError(located(source, lineNo,
                                     "has " + std::to_string(row.size()) +
                                         " columns, the table before it " +
                                         std::to_string(t.columns.size())));
        if (firstColumn == FirstColumn::Time && !row.empty() && !t.columns[0].empty() &&
            !(row[0] > t.columns[0].back())) {
            std::ostringstream times;
            times << "times must increase (" << row[0] << " after " << t.columns[0].back() << ")";
            throw InputError(located(source, lineNo, times.str()));
        }
        for (std::size_t c = 0; c < row.size(); ++c)
            t.columns[c].push_back(row[c]);
    }
    for (auto it = headers.rbegin(); it != headers.rend(); ++it)
        if (it->size() == t.columns.size()) {
            t.names = *it;
            break;
        }
    if (t.names.empty())
        for (std::size_t c = 0; c < t.columns.size(); ++c)
            t.names.push_back("c" + std::to_string(c));
    return t;
}

} // namespace nami
