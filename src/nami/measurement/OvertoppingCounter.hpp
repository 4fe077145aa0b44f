#pragma once
// OvertoppingCounter: wave overtopping per metre of wall through a vertical control line
// x = xLine at the landward edge of a seawall's crest. Each fluid particle is counted
// once, by id, the first time it is seen at x >= xLine (or, in saved snapshots, when it
// has vanished after being seaward: removed in the collection region behind the crest);
// it carries its volume m / rho0 (dx^2 at the initial spacing). A particle that crosses
// back seaward and over again is not counted twice.
#include "nami/particles/Particles.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace nami {

class OvertoppingCounter {
public:
    OvertoppingCounter(double xLine, double rho0) : xLine_(xLine), rho0_(rho0) {}

    // Counts the fluid particles of 'pa' at or past the line not counted before;
    // returns how many were new.
    long update(const Particles& pa);
    // Counts particles (by id and mass) that left the computation uncounted.
    long countVanished(const std::vector<std::int64_t>& ids, const std::vector<double>& masses);

    bool counted(std::int64_t id) const {
        return id >= 0 && std::size_t(id) < counted_.size() && counted_[id];
    }
    double volume() const { return volume_; } // cumulative [m^3 per m of wall]
    long count() const { return count_; }
    double xLine() const { return xLine_; }
    // Restart support: the ids counted so far, and the state rebuilt from them.
    std::vector<std::int64_t> countedIds() const;
    void restore(const std::vector<std::int64_t>& ids, double volume);

private:
    double xLine_, rho0_;
    std::vector<char> counted_; // by id
    double volume_ = 0;
    long count_ = 0;
    void mark(std::int64_t id, double mass);
};

// Mean discharge q [m^3/(m s)] between t0 and t1 of a cumulative-volume record (linear
// interpolation between samples).
double meanDischarge(const std::vector<double>& t, const std::vector<double>& volume, double t0,
                     double t1);

// The summary line of an overtopping count (the solver's and countOvertopping's): the mean
// discharge q over [from, to] in three units, then the particles and volume overtopped by
// 'end'. Where the window holds no stretch of the record (q not finite: averageFrom at or
// after the run's end, or a record of one sample) it says so: no NaN in the table or the log.
std::string dischargeSummary(double q, double from, double to, long particles, double volume,
                             double end);

} // namespace nami
