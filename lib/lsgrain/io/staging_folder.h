// StagingFolder: a hidden folder inside `dir` where a batch writes its files; commit() renames
// every entry into `dir`, and the destructor removes whatever was not committed, so an error or an
// interrupt leaves no output at all (the batch rule of docs/cli.md), not even `dir` when it made it.
// Errors (lsgrain::Error, one line naming the path): `dir` exists but is not a folder, cannot be
// created, or is not writable; a rename fails.
#pragma once
#include <string>
#include <vector>

namespace lsgrain {

/// Creates `dir` (and parents) if missing; throws lsgrain::Error naming it when it is not a
/// writable folder.
void makeOutputFolder(const std::string& dir);

/// Checks, before any work and without creating anything, that `dir` is or can be made a writable
/// folder (its nearest existing ancestor is a writable folder). Throws lsgrain::Error naming it.
void checkOutputFolder(const std::string& dir);

/// Checks, before any work, that `path` can be written: not a folder, and its parent folder exists
/// and is writable. Throws lsgrain::Error naming the path.
void checkOutputFile(const std::string& path);

class StagingFolder {
public:
    explicit StagingFolder(const std::string& dir);
    ~StagingFolder();
    StagingFolder(const StagingFolder&) = delete;
    StagingFolder& operator=(const StagingFolder&) = delete;

    const std::string& path() const { return path_; }  ///< the hidden folder
    std::string file(const std::string& name) const;    ///< path() / name
    /// Move every entry of the staging folder into `dir` (replacing same-named ones) and remove it.
    void commit();
    /// Make `dir` hold the staged entries only: every other entry of `dir` is removed, then commit().
    void commitReplacing();

private:
    std::string dir_, path_;
    bool committed_ = false;
    std::vector<std::string> created_;  ///< folders made for `dir`, innermost first: removed again (when empty) unless committed
};

}  // namespace lsgrain
