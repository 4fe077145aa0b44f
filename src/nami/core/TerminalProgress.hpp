#pragma once
// TerminalProgress: "app: k/N time folders (p %)" on stderr, rewritten in place, for long
// utilities; only when stderr is a terminal, so pipes and logs never see it (and stdout,
// which carries the table, never does).
#include <chrono>
#include <cstddef>
#include <string>

namespace nami {

class TerminalProgress {
public:
    TerminalProgress(std::string application, std::size_t total, std::string unit);
    ~TerminalProgress(); // ends the line if anything was shown
    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;
    void advance(); // one more item done; redraws at most every 0.2 s, and at the last

private:
    std::string application_, unit_;
    std::size_t total_, done_ = 0;
    bool terminal_, shown_ = false;
    std::chrono::steady_clock::time_point last_;
};

} // namespace nami
