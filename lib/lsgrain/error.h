// Error and warning plumbing shared by every module.
// Errors are exceptions carrying a one-line message; warnings go to a sink the caller chooses.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>

namespace lsgrain {

/// A problem with the user's input or options. what() is one line, naming the file where known.
struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Receives one-line warnings (e.g. "inside-out winding flipped"). Empty = discard.
using WarningSink = std::function<void(const std::string&)>;

/// A number as a person writes it (shortest of %g style), for messages.
std::string num(double x);

inline void warn(const WarningSink& sink, const std::string& msg)
{
    if (sink) sink(msg);
}

}  // namespace lsgrain
