#include "lsgrain/for_each_input.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <new>

namespace lsgrain {

std::vector<std::string> forEachInput(const std::vector<std::string>& in, const Callbacks& cb, const std::string& activity,
                                      const std::function<void(std::size_t, const std::string&)>& work)
{
    // Nothing may leave the loop's body: TBB would cancel the whole loop, nested algorithms of the
    // other inputs included, which then stop half done and leave broken grids (seen: a segfault
    // in the next mass integral after Ctrl-C). A stop and unexpected exceptions are rethrown after.
    std::vector<std::string> errors(in.size());
    std::vector<std::exception_ptr> unexpected(in.size());
    std::atomic<bool> stopped{false};
    tbb::parallel_for(std::size_t(0), in.size(), [&](std::size_t i) {
        const std::string stem = std::filesystem::path(in[i]).stem().string();
        try {
            if (cb.stopping()) return;
            work(i, stem);
        } catch (const Interrupted&) {
            stopped = true;
            return;
        } catch (const Error& e) {
            const std::string msg = e.what();
            errors[i] = msg.rfind(in[i], 0) == 0 ? msg : in[i] + ": " + msg;
        } catch (const std::bad_alloc&) {
            errors[i] = in[i] + ": out of memory while " + activity + " (lower the resolution)";
        } catch (...) {
            unexpected[i] = std::current_exception();
            return;
        }
        cb.done(stem);
    });
    if (stopped) throw Interrupted("interrupted while " + activity + ": nothing written");
    for (const auto& e : unexpected)
        if (e) std::rethrow_exception(e);
    return errors;
}

}  // namespace lsgrain
