#include "lsgrain/progress_printer.h"

#include <chrono>
#include <cmath>
#include <unistd.h>

namespace lsgrain {
namespace {

double steadySeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ProgressPrinter::ProgressPrinter(std::FILE* out, bool terminal, ProgressPrinterOptions options, Clock clock)
    : out_(out), terminal_(terminal), options_(std::move(options)), clock_(clock ? std::move(clock) : Clock(steadySeconds))
{
    start_ = clock_();
    if (!terminal_) shown_ = true, last_ = start_;  // a log's first line after one interval: short commands print none
}

ProgressPrinter::~ProgressPrinter() { finish(); }

bool ProgressPrinter::isTerminal(std::FILE* out) { return out && ::isatty(::fileno(out)) == 1; }

bool ProgressPrinter::show(const std::string& text, bool urgent)
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (!terminal_ && options_.everySeconds <= 0) return false;
    const double now = clock_();
    const double gap = terminal_ ? (urgent ? 0.0 : options_.terminalSeconds) : options_.everySeconds;
    if (shown_ && now - last_ < gap) return false;
    shown_ = true, last_ = now;
    if (terminal_) {
        std::fprintf(out_, "\r\033[K%s", text.c_str());
        lineOpen_ = true;
    } else {
        std::fprintf(out_, "%s\n", progressLogLine(now - start_, text, options_.prefix).c_str());
    }
    std::fflush(out_);
    return true;
}

void ProgressPrinter::finish()
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (!lineOpen_) return;
    std::fprintf(out_, "\n");
    std::fflush(out_);
    lineOpen_ = false;
}

std::function<void(const Progress&)> ProgressPrinter::callback()
{
    return [this](const Progress& p) { show(p.text.empty() ? progressText(p) : p.text); };
}

std::string progressLogLine(double elapsedSeconds, const std::string& text, const std::string& prefix)
{
    const long s = elapsedSeconds > 0 ? long(std::floor(elapsedSeconds)) : 0;
    char stamp[40];
    std::snprintf(stamp, sizeof stamp, "[%ld:%02ld:%02ld] ", s / 3600, s / 60 % 60, s % 60);
    return prefix + stamp + text;
}

}  // namespace lsgrain
