// One progress and cancel convention for the long library calls (abradeFiles, runTriaxialStudy):
// the library prints nothing; it reports through these callbacks, and polls stop() between work
// items and steps. A stop ends the call with lsgrain::Interrupted and leaves no partial output.
#pragma once
#include "lsgrain/error.h"

#include <functional>
#include <string>

namespace lsgrain {

/// The caller asked to stop (stop() returned true). An Error, so a plain catch still sees it.
struct Interrupted : Error {
    using Error::Error;
};

struct Callbacks {
    WarningSink warn;                                  ///< one-line warnings
    std::function<void(const std::string&)> status;    ///< work in progress (called often: throttle the display)
    std::function<void(const std::string&)> itemDone;  ///< one item (a particle, a level) finished
    std::function<bool()> stop;                        ///< true: stop as soon as possible

    bool stopping() const { return stop && stop(); }
    void show(const std::string& s) const { if (status) status(s); }
    void done(const std::string& s) const { if (itemDone) itemDone(s); }
};

}  // namespace lsgrain
