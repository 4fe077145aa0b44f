#pragma once
// RestartState: what a time folder holds besides particles.vtu so that a run restarted
// from it continues bit for bit as the uninterrupted run would (<T>/uniform/time, OpenFOAM's
// place for it): the time and step index, the last step's largest acceleration (it sets
// the next time step), the particle ledger, and the state of each function object (the
// overtopping counter's counted ids, ...). Numbers are written with 17 digits, so they
// read back exactly.
#include "nami/dictionary/Dictionary.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace nami {

struct RestartState {
    double time = 0;
    long step = 0;
    double maxAcceleration = 0;
    std::size_t initialFluid = 0, overtopped = 0, removedOther = 0;
    std::size_t removedOverWalls = 0; // of removedOther (0 in files written before it was kept)
    // Writing: entries 'name { ... }' from FunctionObject::writeState, one per object.
    std::string functionObjects;
    // Writing: the wavemaker's state entries (active absorption), "" for none.
    std::string wavemaker;
    // Reading: the file's 'functionObjects' sub-dictionary (FunctionObject::readState).
    std::shared_ptr<const Dictionary> file;
    const Dictionary* functionObjectState(const std::string& name) const;
    const Dictionary* wavemakerState() const; // nullptr when the file has none
};

// "<timeDir>/uniform/time", written atomically.
void writeRestartState(const std::string& timeDir, const RestartState& state);

// True and 'state' filled if the folder has one; throws InputError on a damaged file.
bool readRestartState(const std::string& timeDir, RestartState& state);

// Exact text form of a double (17 significant digits).
std::string exactNumber(double v);

} // namespace nami
