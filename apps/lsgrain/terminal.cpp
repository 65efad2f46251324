#include "terminal.h"

#include "lsgrain/error.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <unistd.h>

namespace lsgrain::cli {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
std::mutex g_ioMutex;
extern "C" void onSignal(int) { g_interrupted = 1; }
}  // namespace

void installInterruptHandler()
{
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

bool interrupted() { return g_interrupted != 0; }

void throwIfInterrupted()
{
    if (interrupted()) throw Interrupted("interrupted: no output written");
}

void printWarning(const std::string& msg)
{
    std::lock_guard<std::mutex> lock(g_ioMutex);
    std::fprintf(stderr, "lsgrain: warning: %s\n", msg.c_str());
}

ProgressLine::ProgressLine(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), tty_(::isatty(STDERR_FILENO) == 1)
{
}

ProgressLine::~ProgressLine()
{
    if (tty_ && (done_ > 0 || lastShow_ > 0.0)) std::fprintf(stderr, "\n");  // errors and summaries start on their own line
}

void ProgressLine::step(const std::string& item)
{
    const std::size_t k = ++done_;
    if (!tty_) return;
    std::lock_guard<std::mutex> lock(g_ioMutex);
    std::fprintf(stderr, "\r\033[K%s [%zu/%zu] %s", what_.c_str(), k, total_, item.c_str());
    std::fflush(stderr);
}

void ProgressLine::show(const std::string& text)
{
    if (!tty_) return;
    std::lock_guard<std::mutex> lock(g_ioMutex);
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (now - lastShow_ < 0.2) return;
    lastShow_ = now;
    std::fprintf(stderr, "\r\033[K%s [%zu/%zu done] %s", what_.c_str(), done_.load(), total_, text.c_str());
    std::fflush(stderr);
}

Callbacks terminalCallbacks(ProgressLine& line)
{
    Callbacks cb;
    cb.warn = printWarning;
    cb.progress = [&line](const lsgrain::Progress& p) { line.show(p.text); };
    cb.itemDone = [&line](const std::string& item) { line.step(item); };
    cb.stop = interrupted;
    return cb;
}

}  // namespace lsgrain::cli
