// AtomicFile: write to a temporary file beside the target and rename it into place on commit(),
// so a failure or interrupt never leaves a partial output. The temporary is removed if not committed.
#pragma once
#include <string>

namespace lsgrain {

class AtomicFile {
public:
    explicit AtomicFile(std::string target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Where to write: same folder as the target, hidden name, same extension.
    const std::string& tempPath() const { return temp_; }
    const std::string& target() const { return target_; }
    /// Rename the temporary onto the target; throws lsgrain::Error on failure.
    void commit();

private:
    std::string target_, temp_;
    bool committed_ = false;
};

}  // namespace lsgrain
