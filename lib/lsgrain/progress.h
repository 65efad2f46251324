// One progress and cancel convention for every long library call: FireyFlow::advanceTo,
// abradeToLevels, studyParticle, abradeFiles, studyFiles, measureFiles, apssCurvatures, TriaxialRun
// (set-up and run), analyzeRun and runTriaxialStudy each take a `const Callbacks&` (last, default empty).
// The library prints nothing. It reports where it stands through callbacks.progress (often, from
// worker threads too: throttle the display), each finished item (a file, a level) through
// itemDone, warnings through warn, and polls stop() between steps. A stop ends the call by
// throwing lsgrain::Interrupted, leaving no partial output (a triaxial run leaves its checkpoint,
// which resume continues).
#pragma once
#include "lsgrain/error.h"

#include <functional>
#include <stdexcept>
#include <string>

namespace lsgrain {

/// The caller asked to stop (stop() returned true). Not an Error: nothing is wrong with the
/// input. what() says what was kept ("nothing written", "checkpoint written").
struct Interrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Where a long call stands.
struct Progress {
    std::string stage;            ///< "abrasion", "measuring", "placing", "compression", "shear", "analysis"
    std::string item;             ///< what is being worked on: a file stem, a level ("A20.0"); "" for the only one
    double done = 0, total = 0;   ///< how far, in `unit`; total 0 = unknown
    std::string unit;             ///< "% mass loss", "% axial strain", "steps", "bodies", "snapshots", "files", "levels"
    double remainingSeconds = -1; ///< wall-clock estimate; -1 = unknown
    std::string text;             ///< all of it as one line for a display (made from the fields when the call gives none)
};

struct Callbacks {
    WarningSink warn;                                  ///< one-line warnings
    std::function<void(const Progress&)> progress;     ///< where the call stands (called often)
    std::function<void(const std::string&)> itemDone;  ///< one item (a particle, a level) finished
    std::function<bool()> stop;                        ///< true: stop as soon as possible

    bool stopping() const { return stop && stop(); }
    /// Throws Interrupted("interrupted WHAT") when stopping(). (Builds `what` on every call: in a
    /// per-step loop, test stopping() first.)
    void checkStop(const std::string& what) const;
    /// Calls progress (filling p.text from the other fields when it is empty).
    void report(Progress p) const;
    void done(const std::string& s) const { if (itemDone) itemDone(s); }
    /// The same callbacks for one item of a batch: progress without an item gets `item`, its text
    /// and every warning are prefixed "ITEM: "; itemDone is dropped (the batch reports the item).
    Callbacks within(const std::string& item) const;
};

/// p.text as report() makes it: "ITEM: STAGE DONE of TOTAL UNIT, N s left".
std::string progressText(const Progress& p);

}  // namespace lsgrain
