#include "lsgrain/io/atomic_file.h"

#include "lsgrain/error.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace lsgrain {

AtomicFile::AtomicFile(std::string target) : target_(std::move(target))
{
    static std::atomic<int> counter{0};
    const std::filesystem::path p(target_);
    const std::string tag = ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    temp_ = (p.parent_path() / ("." + p.stem().string() + tag + p.extension().string())).string();
}

AtomicFile::~AtomicFile()
{
    if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit()
{
    if (std::rename(temp_.c_str(), target_.c_str()) != 0)
        throw Error(target_ + ": cannot write: " + std::strerror(errno));
    committed_ = true;
}

}  // namespace lsgrain
