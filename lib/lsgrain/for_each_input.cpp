#include "lsgrain/for_each_input.h"

#include <tbb/parallel_for.h>

#include <filesystem>
#include <new>

namespace lsgrain {

std::vector<std::string> forEachInput(const std::vector<std::string>& in, const Callbacks& cb, const std::string& activity,
                                      const std::function<void(std::size_t, const std::string&)>& work)
{
    std::vector<std::string> errors(in.size());
    tbb::parallel_for(std::size_t(0), in.size(), [&](std::size_t i) {
        const std::string stem = std::filesystem::path(in[i]).stem().string();
        try {
            if (cb.stopping()) return;
            work(i, stem);
        } catch (const Error& e) {
            const std::string msg = e.what();
            errors[i] = msg.rfind(in[i], 0) == 0 ? msg : in[i] + ": " + msg;
        } catch (const std::bad_alloc&) {
            errors[i] = in[i] + ": out of memory while " + activity + " (lower the resolution)";
        }
        cb.done(stem);
    });
    return errors;
}

}  // namespace lsgrain
