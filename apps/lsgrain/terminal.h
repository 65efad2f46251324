// Terminal helpers for the CLI: progress line (only when stderr is a TTY), warnings, and
// SIGINT/SIGTERM turned into a flag that long loops poll (outputs are written atomically, so an
// interrupt leaves none half-written).
#pragma once
#include <atomic>
#include <string>

namespace lsgrain::cli {

void installInterruptHandler();
bool interrupted();
/// Throws lsgrain::Error("interrupted") when SIGINT/SIGTERM arrived.
void throwIfInterrupted();

void printWarning(const std::string& msg);

class Progress {
public:
    Progress(std::string what, std::size_t total);
    ~Progress();
    void step(const std::string& item);  ///< thread-safe
private:
    std::string what_;
    std::size_t total_;
    std::atomic<std::size_t> done_{0};
    bool tty_;
};

}  // namespace lsgrain::cli
