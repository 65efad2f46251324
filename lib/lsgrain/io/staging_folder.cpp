#include "lsgrain/io/staging_folder.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <atomic>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lsgrain {

void makeOutputFolder(const std::string& dir)
{
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw Error(dir + ": exists and is not a folder");
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create folder: " + ec.message());
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw Error(dir + ": folder is not writable");
}

void checkOutputFolder(const std::string& dir)
{
    std::error_code ec;
    fs::path p = fs::absolute(dir, ec).lexically_normal();
    if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw Error(dir + ": exists and is not a folder");
    while (!p.empty() && !fs::exists(p, ec) && p != p.parent_path()) p = p.parent_path();
    if (!fs::is_directory(p, ec)) throw Error(dir + ": " + p.string() + " is not a folder");
    if (::access(p.c_str(), W_OK | X_OK) != 0) throw Error(dir + ": folder " + p.string() + " is not writable");
}

void checkOutputFile(const std::string& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a file name");
    fs::path parent = fs::path(path).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec)) throw Error(path + ": folder " + parent.string() + " does not exist");
    if (::access(parent.c_str(), W_OK | X_OK) != 0) throw Error(path + ": folder " + parent.string() + " is not writable");
    if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0) throw Error(path + ": file is not writable");
}

StagingFolder::StagingFolder(const std::string& dir) : dir_(dir)
{
    std::error_code e;
    for (fs::path p = fs::absolute(dir, e).lexically_normal(); !p.empty() && !fs::exists(p, e) && p != p.parent_path(); p = p.parent_path())
        created_.push_back(p.string());  // innermost first
    makeOutputFolder(dir);
    static std::atomic<int> counter{0};
    path_ = (fs::path(dir) / (".lsgrain-staging-" + std::to_string(::getpid()) + "-" + std::to_string(counter++))).string();
    std::error_code ec;
    fs::remove_all(path_, ec);
    if (!fs::create_directory(path_, ec)) throw Error(dir + ": cannot create a staging folder: " + ec.message());
}

StagingFolder::~StagingFolder()
{
    std::error_code ec;
    if (committed_) return;
    fs::remove_all(path_, ec);
    for (const auto& p : created_) fs::remove(p, ec);  // only if still empty: folders we made are gone too
}

std::string StagingFolder::file(const std::string& name) const { return (fs::path(path_) / name).string(); }

namespace {

/// Move the entries of `from` into `to`: files replace same-named files, folders merge.
void moveInto(const fs::path& from, const fs::path& to)
{
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(from)) {
        const fs::path target = to / e.path().filename();
        const bool isDir = e.is_directory(ec);
        if (fs::is_directory(target, ec)) {
            if (!isDir) throw Error(target.string() + ": is a folder, cannot replace it with a file");
            moveInto(e.path(), target);
            continue;
        }
        fs::rename(e.path(), target, ec);
        if (ec) throw Error(target.string() + ": cannot write: " + ec.message());
    }
}

}  // namespace

void StagingFolder::commit()
{
    moveInto(path_, dir_);
    std::error_code ec;
    fs::remove_all(path_, ec);
    committed_ = true;
    syncFolder(dir_);  // the renames reach the disk (each file was synced when written)
}

void StagingFolder::commitReplacing()
{
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_)) {
        if (e.path() == fs::path(path_)) continue;
        fs::remove_all(e.path(), ec);
        if (ec) throw Error(e.path().string() + ": cannot remove: " + ec.message());
    }
    commit();
}

}  // namespace lsgrain
