// Terminal helpers for the CLI: progress (a line rewritten on a terminal, a stamped line every
// --progress-every seconds in a log file: lsgrain/progress_printer.h), warnings, and SIGINT/SIGTERM turned into a flag that long loops poll (outputs are written atomically, so an
// interrupt leaves none half-written).
#pragma once
#include "lsgrain/progress.h"
#include "lsgrain/progress_printer.h"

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

/// Seconds between progress lines when stderr is not a terminal (--progress-every; 0: none).
void setProgressEvery(double seconds);

class ProgressLine {
public:
    ProgressLine(std::string what, std::size_t total);
    ~ProgressLine();
    void step(const std::string& item);  ///< one item done (thread-safe)
    void show(const std::string& text);  ///< status of work in progress, throttled (thread-safe)
private:
    std::string counted(const std::string& text) const;  ///< "WHAT [k/total] TEXT", or TEXT for one task
    std::string what_;
    std::size_t total_;
    std::atomic<std::size_t> done_{0};
    ProgressPrinter printer_;
};

/// The library's callbacks for a command: warnings printed, progress on `line`, stop on Ctrl-C.
Callbacks terminalCallbacks(ProgressLine& line);

}  // namespace lsgrain::cli
