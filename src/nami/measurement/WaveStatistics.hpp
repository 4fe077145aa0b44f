#pragma once
// Zero-crossing wave statistics (Goda 2010, "Random Seas and Design of Maritime
// Structures"): a wave runs from one up-crossing (or down-crossing) of the mean level to
// the next; its height is max - min inside it, its period the time between crossings.
// The mean level is the mean of the record over the window.
#include <vector>

namespace nami {

struct WaveStatistics {
    int waves = 0;
    double meanHeight = 0, significantHeight = 0, maxHeight = 0; // H_mean, H_1/3, H_max
    double meanPeriod = 0, meanLevel = 0;
    std::vector<double> heights, periods; // each wave, in order
    std::vector<double> crossings;        // the crossing times; wave k lies between k and k+1
};

// Samples with from <= t <= to; crossings are interpolated linearly between samples.
WaveStatistics zeroCrossingStatistics(const std::vector<double>& t, const std::vector<double>& y,
                                      double from, double to, bool downCrossing = false);

} // namespace nami
