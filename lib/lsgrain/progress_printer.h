// A progress display for a front end's stderr (lsgrain, lsgrain-liggghts, user tools): on a
// terminal one line rewritten in place, at most five times a second; elsewhere (a batch job's log
// file under Slurm or nohup) one whole line every `everySeconds`, stamped with the elapsed time,
// as LAMMPS prints its thermo lines. The library's calls print nothing: pass callback() as
// Callbacks::progress.
#pragma once
#include "lsgrain/progress.h"

#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace lsgrain {

struct ProgressPrinterOptions {
    double everySeconds = 60;       ///< between lines in a log; 0: no lines there (a terminal still shows them)
    double terminalSeconds = 0.2;   ///< between rewrites of a terminal's line
    std::string prefix;             ///< before each log line, e.g. "lsgrain: "
};

class ProgressPrinter {
public:
    using Clock = std::function<double()>;  ///< monotonic seconds (tests inject their own)
    /// Writes to `out`; `terminal`: rewrite one line ("\r", erase to its end) instead of appending.
    /// An empty clock is std::chrono::steady_clock. The elapsed time counts from here.
    ProgressPrinter(std::FILE* out, bool terminal, ProgressPrinterOptions options = {}, Clock clock = {});
    ~ProgressPrinter();
    ProgressPrinter(const ProgressPrinter&) = delete;
    ProgressPrinter& operator=(const ProgressPrinter&) = delete;

    /// Whether `out` is a terminal (isatty on its descriptor).
    static bool isTerminal(std::FILE* out);

    /// Prints `text` when the throttle allows: on a terminal the first call, then once
    /// `terminalSeconds` have passed since the last line; in a log once `everySeconds` have passed
    /// since the last line or the start (a command shorter than that prints none). `urgent` (a finished item)
    /// skips the terminal's throttle only: a log keeps its spacing. Returns whether it printed.
    /// Thread-safe.
    bool show(const std::string& text, bool urgent = false);
    /// Ends a terminal's line with a newline when one is showing (before errors and summaries).
    void finish();
    /// For Callbacks::progress: shows p.text (progressText(p) when empty).
    std::function<void(const Progress&)> callback();

    bool terminal() const { return terminal_; }

private:
    std::FILE* out_;
    bool terminal_;
    ProgressPrinterOptions options_;
    Clock clock_;
    double start_ = 0, last_ = 0;
    bool shown_ = false, lineOpen_ = false;
    std::mutex mutex_;
};

/// A log line: "PREFIX[H:MM:SS] TEXT" (elapsed time, whole seconds rounded down).
std::string progressLogLine(double elapsedSeconds, const std::string& text, const std::string& prefix = "");

}  // namespace lsgrain
