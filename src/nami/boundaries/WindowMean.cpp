#include "nami/boundaries/WindowMean.hpp"

#include "nami/dictionary/Dictionary.hpp"
#include "nami/solver/RestartState.hpp"

#include <cmath>
#include <sstream>

namespace nami {

WindowMean::WindowMean(double window, int bins)
    : window_(window), width_(window / bins), bins_(bins) {}

void WindowMean::closeBin(double integral) {
    if (complete_.size() < std::size_t(bins_)) {
        complete_.push_back(integral);
    } else {
        complete_[next_] = integral;
        next_ = (next_ + 1) % complete_.size();
    }
    mean_ = sumOldestFirst() / (double(complete_.size()) * width_);
}

double WindowMean::sumOldestFirst() const {
    // Summed afresh (bins is small): no round-off creeps in over a long run, and in the
    // order a restarted run sums them.
    double sum = 0;
    for (std::size_t k = 0; k < complete_.size(); ++k)
        sum += complete_[(next_ + k) % complete_.size()];
    return sum;
}

double WindowMean::add(double t, double v) {
    if (!started_) {
        started_ = true, binStart_ = t, lastT_ = t, lastV_ = v;
        return mean_;
    }
    // Split the step's trapezoid at each bin boundary it crosses (the signal linear in it).
    while (t >= binStart_ + width_) {
        const double tb = binStart_ + width_;
        const double vb = lastV_ + (v - lastV_) * (tb - lastT_) / (t - lastT_);
        closeBin(integral_ + 0.5 * (lastV_ + vb) * (tb - lastT_));
        integral_ = 0, binStart_ = tb, lastT_ = tb, lastV_ = vb;
    }
    integral_ += 0.5 * (lastV_ + v) * (t - lastT_);
    lastT_ = t, lastV_ = v;
    return mean_;
}

std::string WindowMean::stateEntry(const std::string& keyword) const {
    // The ring oldest first, then the open bin: a restart continues bit for bit.
    std::ostringstream s;
    s << keyword << " (" << exactNumber(binStart_) << " " << exactNumber(integral_) << " "
      << exactNumber(lastT_) << " " << exactNumber(lastV_) << " " << (started_ ? 1 : 0);
    for (std::size_t k = 0; k < complete_.size(); ++k)
        s << " " << exactNumber(complete_[(next_ + k) % complete_.size()]);
    s << " );\n";
    return s.str();
}

void WindowMean::restoreState(const Dictionary& d, const std::string& keyword) {
    const std::vector<double> v = d.get<std::vector<double>>(keyword);
    if (v.size() < 5 || v.size() > 5 + std::size_t(bins_))
        d.fail(keyword, "needs 'binStart integral lastTime lastValue started' and at most " +
                            std::to_string(bins_) + " bin integrals");
    binStart_ = v[0], integral_ = v[1], lastT_ = v[2], lastV_ = v[3], started_ = v[4] != 0;
    complete_.assign(v.begin() + 5, v.end());
    next_ = 0;
    mean_ = complete_.empty() ? 0 : sumOldestFirst() / (double(complete_.size()) * width_);
}

} // namespace nami
