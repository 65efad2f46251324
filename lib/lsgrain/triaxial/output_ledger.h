// OutputLedger: what a triaxial run had written when it wrote a checkpoint, so that a resume can
// tell its outputs from damaged ones. It holds the length and 64-bit FNV-1a of each file the run
// appends to (timeseries.csv, micro.csv), the size and FNV-1a of each snapshot file
// (contacts/contacts_*, vtk/*.vtp, each written once) and the text of the files the run rewrites
// (vtk/*.pvd). restore() checks the run folder against it and, only when every file agrees, cuts
// the appended files back to their recorded length, removes the snapshot files written after the
// checkpoint and rewrites the .pvd files: the resumed run then writes the uninterrupted run's bytes.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

class OutputLedger {
public:
    /// `name` (relative to the run folder) now holds `text` alone.
    void start(const std::string& name, const std::string& text);
    /// `text` was appended to `name`.
    void append(const std::string& name, const std::string& text);
    /// Hashes the snapshot files in DIR/contacts and DIR/vtk not listed yet and reads the .pvd files
    /// (before each checkpoint).
    void update(const std::string& dir);

    /// Field by field; load() throws lsgrain::Error "PATH: corrupt (output ledger)".
    void save(std::ostream& out) const;
    void load(std::istream& in, const std::string& path);

    /// Throws lsgrain::Error "DIR/FILE: problem; ..." (one line, nothing changed) when a recorded
    /// file is missing, shorter than recorded, or differs from its checksum; then trims as above.
    void restore(const std::string& dir) const;

private:
    struct Entry {
        std::string name;
        std::uint64_t bytes = 0, hash = 0;
    };
    std::vector<Entry> appended_, written_;                    // written_: sorted by name
    std::vector<std::pair<std::string, std::string>> rewritten_;  // name, text
};

/// True for a file name the run writes as a snapshot ("contacts/contacts_0000001000.bin", "vtk/walls_000003.vtp").
bool isSnapshotOutput(const std::string& relativeName);

}  // namespace lsgrain
