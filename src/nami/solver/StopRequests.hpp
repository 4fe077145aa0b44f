#pragma once
// Ways to end a running solver cleanly, each after writing a complete time folder:
// SIGINT (Ctrl-C) and SIGTERM (a batch system's kill), and OpenFOAM's convention of
// editing system/controlDict while the run goes on: 'stopAt writeNow;' (write and stop),
// 'noWriteNow' (stop at once), 'nextWrite' (stop after the next scheduled write),
// 'endTime' with a changed endTime (run on to it).
#include <ctime>
#include <string>

namespace nami {

// Installs the SIGINT/SIGTERM handlers (a second signal ends the process at once).
void installStopSignalHandlers();
// The signal received since the handlers were installed, 0 if none.
int pendingStopSignal();

// Re-reads system/controlDict when its modification time changes.
class ControlDictWatcher {
public:
    explicit ControlDictWatcher(std::string path);
    // True if the file changed since the last call and was read: stopAt and endTime then
    // hold its entries. A file that does not read is reported on stderr and ignored, so a
    // typo made while a run goes on never ends the run.
    bool poll(std::string& stopAt, double& endTime);

private:
    std::string path_;
    std::timespec stamp_{};
};

} // namespace nami
