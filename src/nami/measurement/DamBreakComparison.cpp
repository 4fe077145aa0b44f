#include "nami/measurement/DamBreakComparison.hpp"

#include "nami/core/InputError.hpp"
#include "nami/io/TableReader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace nami {

double Series::at(double time) const {
    if (t.empty() || time < t.front() || time > t.back())
        return std::numeric_limits<double>::quiet_NaN();
    const auto it = std::lower_bound(t.begin(), t.end(), time);
    const std::size_t k = std::size_t(it - t.begin());
    if (k == 0) return y[0];
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return y[k - 1] + w * (y[k] - y[k - 1]);
}

Series readValidationCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open validation data");
    Series s;
    std::string line;
    int lineNo = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        if (!header) { // column names
            header = true;
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        double a, b;
        if (!(ss >> a >> b))
            throw InputError(path + ":" + std::to_string(lineNo) + ": expected two numbers");
        s.t.push_back(a), s.y.push_back(b);
    }
    return s;
}

Series readTableColumns(const std::string& path, int timeColumn, int valueColumn) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open table");
    const Table table = readTable(in, path, FirstColumn::Time);
    if (int(table.columns.size()) <= std::max(timeColumn, valueColumn))
        throw InputError(path + ": has " + std::to_string(table.columns.size()) +
                         " columns, needs " +
                         std::to_string(std::max(timeColumn, valueColumn) + 1));
    return Series{table.columns[timeColumn], table.columns[valueColumn]};
}

namespace {
double rmsAt(const Series& sim, const Series& exp, double Tmin, double Tmax, double shift,
             std::vector<ComparisonRow>* rows) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < exp.t.size(); ++k) {
        const double T = exp.t[k];
        // Only points the run covers: T inside [Tmin, Tmax] and inside the record.
        if (T < Tmin - 1e-12 || T > Tmax + 1e-12 || sim.t.empty() || T > sim.t.back()) continue;
        const double z = sim.at(T + shift);
        if (!std::isfinite(z)) return std::numeric_limits<double>::infinity();
        const double e = (z - exp.y[k]) / exp.y[k];
        sum += e * e;
        ++n;
        if (rows) rows->push_back({T, exp.y[k], z, e});
    }
    return n ? std::sqrt(sum / n) : std::numeric_limits<double>::infinity();
}
} // namespace

Comparison compareSeries(const Series& sim, const Series& exp, double Tmin, double Tmax,
                         double maxShift) {
    Comparison c;
    c.rmsUnshifted = rmsAt(sim, exp, Tmin, Tmax, 0, &c.rows);
    c.rmsShifted = c.rmsUnshifted;
    const int steps = 200;
    for (int k = -steps; k <= steps; ++k) {
        const double shift = maxShift * k / steps;
        const double r = rmsAt(sim, exp, Tmin, Tmax, shift, nullptr);
        if (r < c.rmsShifted) c.rmsShifted = r, c.bestShift = shift;
    }
    return c;
}

std::string validationDataDir() {
    if (const char* dir = std::getenv("NAMI_DIR")) return std::string(dir) + "/etc/validation";
    return NAMI_SOURCE_ETC "/validation";
}

} // namespace nami
