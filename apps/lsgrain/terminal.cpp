#include "terminal.h"

#include "lsgrain/error.h"

#include <csignal>
#include <cstdio>
#include <mutex>

namespace lsgrain::cli {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
std::mutex g_ioMutex;
double g_progressEvery = 60;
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

void setProgressEvery(double seconds) { g_progressEvery = seconds; }

ProgressLine::ProgressLine(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total),
      printer_(stderr, ProgressPrinter::isTerminal(stderr), ProgressPrinterOptions{g_progressEvery, 0.2, "lsgrain: "})
{
}

ProgressLine::~ProgressLine()
{
    std::lock_guard<std::mutex> lock(g_ioMutex);
    printer_.finish();  // errors and summaries start on their own line
}

std::string ProgressLine::counted(const std::string& text) const
{
    if (total_ == 0) return text;  // one task: its text names the stage
    return what_ + " [" + std::to_string(done_.load()) + "/" + std::to_string(total_) + "] " + text;
}

void ProgressLine::step(const std::string& item)
{
    ++done_;
    std::lock_guard<std::mutex> lock(g_ioMutex);
    printer_.show(counted(item + " done"), true);
}

void ProgressLine::show(const std::string& text)
{
    std::lock_guard<std::mutex> lock(g_ioMutex);
    printer_.show(counted(text));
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
