#include "nami/measurement/WaveStatistics.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace nami {

WaveStatistics zeroCrossingStatistics(const std::vector<double>& t, const std::vector<double>& y,
                                      double from, double to, bool down) {
    WaveStatistics s;
    std::vector<double> tw, yw;
    for (std::size_t k = 0; k < std::min(t.size(), y.size()); ++k)
        if (t[k] >= from && t[k] <= to) tw.push_back(t[k]), yw.push_back(y[k]);
    if (tw.size() < 2) return s;
    s.meanLevel = std::accumulate(yw.begin(), yw.end(), 0.0) / double(yw.size());
    // Crossing k lies between samples idx[k]-1 and idx[k].
    std::vector<double> crossTime;
    std::vector<std::size_t> crossIdx;
    for (std::size_t k = 1; k < tw.size(); ++k) {
        const double a = yw[k - 1] - s.meanLevel, b = yw[k] - s.meanLevel;
        const bool crosses = down ? (a >= 0 && b < 0) : (a < 0 && b >= 0);
        if (!crosses) continue;
        crossTime.push_back(tw[k - 1] + (tw[k] - tw[k - 1]) * a / (a - b));
        crossIdx.push_back(k);
    }
    for (std::size_t c = 1; c < crossIdx.size(); ++c) {
        double hi = -1e300, lo = 1e300;
        for (std::size_t k = crossIdx[c - 1]; k < crossIdx[c]; ++k)
            hi = std::max(hi, yw[k]), lo = std::min(lo, yw[k]);
        s.heights.push_back(hi - lo);
        s.periods.push_back(crossTime[c] - crossTime[c - 1]);
    }
    s.crossings = crossTime;
    s.waves = int(s.heights.size());
    if (s.waves == 0) return s;
    s.meanHeight = std::accumulate(s.heights.begin(), s.heights.end(), 0.0) / s.waves;
    s.meanPeriod = std::accumulate(s.periods.begin(), s.periods.end(), 0.0) / s.waves;
    std::vector<double> sorted = s.heights;
    std::sort(sorted.begin(), sorted.end(), std::greater<double>());
    const int third = std::max(1, s.waves / 3);
    s.significantHeight = std::accumulate(sorted.begin(), sorted.begin() + third, 0.0) / third;
    s.maxHeight = sorted.front();
    return s;
}

} // namespace nami
