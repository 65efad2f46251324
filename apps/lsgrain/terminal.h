// Terminal helpers for the CLI: progress line (only when stderr is a TTY), warnings, and
// SIGINT/SIGTERM turned into a flag that long loops poll (outputs are written atomically, so an
// interrupt leaves none half-written).
#pragma once
#include "lsgrain/progress.h"

#include <atomic>
#include <chrono>
#include <string>

namespace lsgrain::cli {

void installInterruptHandler();
bool interrupted();
/// Throws lsgrain::Interrupted("interrupted: no output written") when SIGINT/SIGTERM arrived.
void throwIfInterrupted();

void printWarning(const std::string& msg);

/// Wall seconds since t0 (benchmarks).
inline double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class ProgressLine {
public:
    ProgressLine(std::string what, std::size_t total);
    ~ProgressLine();
    void step(const std::string& item);  ///< one item done (thread-safe)
    void show(const std::string& text);  ///< status of work in progress, at most 5 per second (thread-safe)
private:
    double lastShow_ = 0.0;
    std::string what_;
    std::size_t total_;
    std::atomic<std::size_t> done_{0};
    bool tty_;
};

/// The library's callbacks for a command: warnings printed, progress on `line`, stop on Ctrl-C.
Callbacks terminalCallbacks(ProgressLine& line);

}  // namespace lsgrain::cli
