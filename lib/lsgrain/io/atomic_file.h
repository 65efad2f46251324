// AtomicFile: write to a temporary file beside the target and rename it into place on commit(),
// so a failure, a full disk or an interrupt never leaves a partial output and never replaces a
// previous target. The temporary is removed if not committed.
// Every error is an lsgrain::Error of one line naming the target (not the hidden temporary).
#pragma once
#include <cstdio>
#include <iosfwd>
#include <string>
#include <string_view>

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

    /// Writes `bytes` as the whole temporary with checked I/O; commit() then checks its size.
    void write(std::string_view bytes);
    /// Closes a stream that wrote tempPath(); throws when any write through it failed (a full disk).
    void close(std::ofstream& f) const;
    /// The same for a C stream (the handle is closed whatever happens).
    void close(std::FILE* f) const;
    /// Checks the temporary (a regular file of the size write() wrote), flushes it to the disk
    /// (fsync), renames it onto the target and flushes the folder (fsync).
    void commit();

private:
    [[noreturn]] void fail(const std::string& what, int err) const;

    std::string target_, temp_;
    long long expectedBytes_ = -1;  ///< set by write(); -1: not known
    bool committed_ = false;
};

/// fsync of a folder, so that renames into it survive a crash; throws lsgrain::Error naming `dir`
/// (file systems that cannot sync folders are not an error).
void syncFolder(const std::string& dir);

}  // namespace lsgrain
