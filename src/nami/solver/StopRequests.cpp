#include "nami/solver/StopRequests.hpp"

#include "nami/core/InputError.hpp"
#include "nami/dictionary/DictionaryReader.hpp"

#include <csignal>
#include <cstdio>
#include <sys/stat.h>

namespace nami {

namespace {
volatile std::sig_atomic_t receivedSignal = 0;

extern "C" void onStopSignal(int sig) {
    if (receivedSignal != 0) {
        std::signal(sig, SIG_DFL); // the second Ctrl-C: stop now, without writing
        std::raise(sig);
    }
    receivedSignal = sig;
}

std::timespec modificationTime(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return st.st_mtim;
}
} // namespace

void installStopSignalHandlers() {
    receivedSignal = 0;
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
}

int pendingStopSignal() { return receivedSignal; }

ControlDictWatcher::ControlDictWatcher(std::string path)
    : path_(std::move(path)), stamp_(modificationTime(path_)) {}

bool ControlDictWatcher::poll(std::string& stopAt, double& endTime) {
    const std::timespec now = modificationTime(path_);
    if (now.tv_sec == stamp_.tv_sec && now.tv_nsec == stamp_.tv_nsec) return false;
    stamp_ = now;
    try {
        auto d = readDictionary(path_, "system/controlDict");
        const std::string s = d->getChoiceOrDefault(
            "stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
        const double e = d->getPositive("endTime");
        stopAt = s, endTime = e;
        return true;
    } catch (const InputError& e) {
        std::fprintf(stderr, "Warning: system/controlDict changed but does not read (%s); the "
                             "run goes on with the settings it had\n",
                     e.what());
        return false;
    }
}

} // namespace nami
