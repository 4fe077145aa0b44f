#pragma once
// WindowMean: the mean of a signal over the last 'window' seconds, from samples at
// irregular times (the solver's steps). The signal is integrated (trapezoids) into bins of
// window/bins; the mean is that of the last 'bins' complete bins, so it is the exact
// integral over one window (ending at the last bin boundary) divided by its length. Over a
// window of one wave period it is exactly 0 for a sinusoid of that period and its
// harmonics, whatever their phase: subtracting it takes out the mean (a bias, set-down) and
// leaves the waves' frequencies untouched, with no phase shift.
#include <string>
#include <vector>

namespace nami {

class Dictionary;

class WindowMean {
public:
    WindowMean() = default;
    WindowMean(double window, int bins);

    // Adds the sample (t, v), t later than the last; returns the mean now (that of the
    // complete bins so far while fewer than a window's are complete; 0 before the first).
    double add(double t, double v);
    double mean() const { return mean_; }
    double window() const { return window_; }

    // Restart state: one entry ("windowMean (...)") and its reading back (exact).
    std::string stateEntry(const std::string& keyword) const;
    void restoreState(const Dictionary& state, const std::string& keyword);

private:
    double window_ = 0, width_ = 0; // window and bin width [s]
    int bins_ = 0;
    double binStart_ = 0, integral_ = 0; // start of the open bin; its integral so far
    double lastT_ = 0, lastV_ = 0;
    bool started_ = false;
    std::vector<double> complete_; // integrals of the complete bins, oldest first (ring)
    std::size_t next_ = 0;         // where the next complete bin goes once the ring is full
    double mean_ = 0;
    void closeBin(double integral);
    double sumOldestFirst() const;
};

} // namespace nami
