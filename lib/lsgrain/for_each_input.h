// forEachInput: the per-file loop of the batch calls (abradeFiles, studyFiles). Runs work(i, stem)
// for every input in parallel (TBB), after a stop check; reports each finished stem through
// callbacks.done. An lsgrain::Error from input i becomes "FILE: message" at i of the result (the
// message as is when it already names the file), std::bad_alloc "FILE: out of memory while
// ACTIVITY (lower the resolution)"; "" where the input succeeded. The caller decides what to do
// with the failures (stop the batch or skip them). A stop (Interrupted) ends every input and is
// thrown once the loop has ended; so is any other exception (nothing escapes a TBB body).
#pragma once
#include "lsgrain/progress.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace lsgrain {

std::vector<std::string> forEachInput(const std::vector<std::string>& inputs, const Callbacks& callbacks, const std::string& activity,
                                      const std::function<void(std::size_t i, const std::string& stem)>& work);

}  // namespace lsgrain
