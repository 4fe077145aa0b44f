#include "nami/measurement/OvertoppingCounter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace nami {

void OvertoppingCounter::mark(std::int64_t id, double mass) {
    if (std::size_t(id) >= counted_.size()) counted_.resize(std::size_t(id) + 1, 0);
    counted_[id] = 1;
    volume_ += mass / rho0_;
    ++count_;
}

long OvertoppingCounter::update(const Particles& pa) {
    long added = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.isFluid(i) && pa.x[i] >= xLine_ && !counted(pa.id[i])) {
            mark(pa.id[i], pa.m[i]);
            ++added;
        }
    return added;
}

long OvertoppingCounter::countVanished(const std::vector<std::int64_t>& ids,
                                       const std::vector<double>& masses) {
    long added = 0;
    for (std::size_t k = 0; k < ids.size(); ++k)
        if (!counted(ids[k])) mark(ids[k], masses[k]), ++added;
    return added;
}

std::vector<std::int64_t> OvertoppingCounter::countedIds() const {
    std::vector<std::int64_t> ids;
    for (std::size_t id = 0; id < counted_.size(); ++id)
        if (counted_[id]) ids.push_back(std::int64_t(id));
    return ids;
}

void OvertoppingCounter::restore(const std::vector<std::int64_t>& ids, double volume) {
    counted_.clear();
    for (const std::int64_t id : ids)
        if (std::size_t(id) >= counted_.size()) counted_.resize(std::size_t(id) + 1, 0);
    for (const std::int64_t id : ids)
        counted_[std::size_t(id)] = 1;
    count_ = long(ids.size());
    volume_ = volume; // the exact sum as accumulated, not re-summed in another order
}

double meanDischarge(const std::vector<double>& t, const std::vector<double>& v, double t0,
                     double t1) {
    if (t.size() < 2 || t1 <= t0) return std::numeric_limits<double>::quiet_NaN();
    auto at = [&](double time) {
        if (time <= t.front()) return v.front();
        if (time >= t.back()) return v.back();
        const std::size_t k = std::size_t(std::lower_bound(t.begin(), t.end(), time) - t.begin());
        const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
        return v[k - 1] + w * (v[k] - v[k - 1]);
    };
    const double a = std::max(t0, t.front()), b = std::min(t1, t.back());
    return b > a ? (at(b) - at(a)) / (b - a) : std::numeric_limits<double>::quiet_NaN();
}

std::string dischargeSummary(double q, double from, double to, long particles, double volume,
                             double end) {
    char line[320];
    if (std::isfinite(q))
        std::snprintf(line, sizeof line,
                      "mean discharge q over %g-%g s: %.6g m3/(m s) = %.6g l/(s m) = %.6g "
                      "cm3/cm/s; %ld particles, %.6g m3/m overtopped by %g s",
                      from, to, q, 1e3 * q, 1e4 * q, particles, volume, end);
    else
        std::snprintf(line, sizeof line,
                      "no mean discharge q over %g-%g s: the record holds no stretch of time "
                      "there; %ld particles, %.6g m3/m overtopped by %g s",
                      from, to, particles, volume, end);
    return line;
}

} // namespace nami
