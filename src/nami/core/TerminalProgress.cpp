#include "nami/core/TerminalProgress.hpp"

#include <cstdio>
#include <unistd.h>

namespace nami {

TerminalProgress::TerminalProgress(std::string application, std::size_t total, std::string unit)
    : application_(std::move(application)), unit_(std::move(unit)), total_(total),
      terminal_(isatty(STDERR_FILENO) != 0) {}

TerminalProgress::~TerminalProgress() {
    if (shown_) std::fprintf(stderr, "\n");
}

void TerminalProgress::advance() {
    ++done_;
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && done_ < total_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r%s: %zu/%zu %s (%.0f %%)", application_.c_str(), done_, total_,
                 unit_.c_str(), total_ ? 100.0 * double(done_) / double(total_) : 100.0);
    std::fflush(stderr);
}

} // namespace nami
