#include "lsgrain/triaxial/output_ledger.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"
#include "lsgrain/triaxial/checkpoint_guard.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>

namespace lsgrain {
namespace {

namespace fs = std::filesystem;
constexpr std::uint64_t kLedgerFnvBasis = 0xcbf29ce484222325ull;

/// FNV-1a of the first `bytes` bytes of `path`; false when the file is shorter or unreadable.
bool hashFilePrefix(const std::string& path, std::uint64_t bytes, std::uint64_t& hash)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    std::vector<char> buf(1 << 20);
    hash = kLedgerFnvBasis;
    for (std::uint64_t left = bytes; left > 0;) {
        const std::size_t n = std::size_t(std::min<std::uint64_t>(left, buf.size()));
        if (!f.read(buf.data(), std::streamsize(n))) return false;
        hash = fnv1a64(buf.data(), n, hash), left -= n;
    }
    return true;
}

std::string readWholeFile(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

void ledgerPutU64(std::ostream& o, std::uint64_t v)
{
    char b[8];
    std::memcpy(b, &v, 8);
    o.write(b, 8);
}
void ledgerPutText(std::ostream& o, const std::string& s) { ledgerPutU64(o, s.size()), o.write(s.data(), std::streamsize(s.size())); }

struct LedgerReader {
    std::istream& in;
    std::string path;
    std::uint64_t u64()
    {
        char b[8];
        if (!in.read(b, 8)) fail();
        std::uint64_t v = 0;
        std::memcpy(&v, b, 8);
        return v;
    }
    std::string text()
    {
        const std::uint64_t n = u64();
        if (n > (1ull << 30)) fail();
        std::string s(std::size_t(n), '\0');
        if (n > 0 && !in.read(s.data(), std::streamsize(n))) fail();
        return s;
    }
    [[noreturn]] void fail() const { throw Error(path + ": corrupt (output ledger)"); }
};

const char* const kSnapshotFolders[] = {"contacts", "vtk"};

}  // namespace

bool isSnapshotOutput(const std::string& name)
{
    const fs::path p(name);
    const std::string folder = p.parent_path().string(), stem = p.stem().string(), ext = p.extension().string();
    if (folder == "contacts") return stem.rfind("contacts_", 0) == 0 && (ext == ".bin" || ext == ".csv");
    if (folder == "vtk") return ext == ".vtp" && (stem.rfind("bodies_", 0) == 0 || stem.rfind("contacts_", 0) == 0 || stem.rfind("walls_", 0) == 0);
    return false;
}

void OutputLedger::start(const std::string& name, const std::string& text)
{
    auto it = std::find_if(appended_.begin(), appended_.end(), [&](const Entry& e) { return e.name == name; });
    if (it == appended_.end()) it = appended_.insert(appended_.end(), Entry{name, 0, 0});
    it->bytes = text.size(), it->hash = fnv1a64(text.data(), text.size());
}

void OutputLedger::append(const std::string& name, const std::string& text)
{
    auto it = std::find_if(appended_.begin(), appended_.end(), [&](const Entry& e) { return e.name == name; });
    if (it == appended_.end()) throw Error(name + ": appended to before it was started");
    it->bytes += text.size(), it->hash = fnv1a64(text.data(), text.size(), it->hash);
}

void OutputLedger::update(const std::string& dir)
{
    std::vector<std::string> names;
    rewritten_.clear();
    for (const char* folder : kSnapshotFolders) {
        if (!fs::is_directory(dir + "/" + folder)) continue;
        for (const auto& e : fs::directory_iterator(dir + "/" + folder)) {
            const std::string name = std::string(folder) + "/" + e.path().filename().string();
            if (isSnapshotOutput(name)) names.push_back(name);
            else if (e.path().extension() == ".pvd") rewritten_.emplace_back(name, readWholeFile(e.path().string()));
        }
    }
    std::sort(rewritten_.begin(), rewritten_.end());
    for (const auto& name : names) {
        const auto at = std::lower_bound(written_.begin(), written_.end(), name, [](const Entry& e, const std::string& n) { return e.name < n; });
        if (at != written_.end() && at->name == name) continue;  // snapshot files are written once
        Entry e{name, std::uint64_t(fs::file_size(dir + "/" + name)), 0};
        if (!hashFilePrefix(dir + "/" + name, e.bytes, e.hash)) throw Error(dir + "/" + name + ": cannot read");
        written_.insert(at, e);
    }
}

void OutputLedger::save(std::ostream& o) const
{
    for (const auto* list : {&appended_, &written_}) {
        ledgerPutU64(o, list->size());
        for (const Entry& e : *list) ledgerPutText(o, e.name), ledgerPutU64(o, e.bytes), ledgerPutU64(o, e.hash);
    }
    ledgerPutU64(o, rewritten_.size());
    for (const auto& [name, text] : rewritten_) ledgerPutText(o, name), ledgerPutText(o, text);
}

void OutputLedger::load(std::istream& in, const std::string& path)
{
    LedgerReader r{in, path};
    for (auto* list : {&appended_, &written_}) {
        const std::uint64_t n = r.u64();
        if (n > (1ull << 24)) r.fail();
        list->clear();
        for (std::uint64_t k = 0; k < n; ++k) {
            Entry e;
            e.name = r.text(), e.bytes = r.u64(), e.hash = r.u64();
            list->push_back(std::move(e));
        }
    }
    if (!std::is_sorted(written_.begin(), written_.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; })) r.fail();
    const std::uint64_t n = r.u64();
    if (n > 64) r.fail();
    rewritten_.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
        std::string name = r.text();
        rewritten_.emplace_back(std::move(name), r.text());
    }
}

void OutputLedger::restore(const std::string& dir) const
{
    const std::string again = "; the run's outputs no longer match its checkpoint: run again without --resume";
    // Every check first: a refused resume changes nothing.
    for (const auto* list : {&appended_, &written_})
        for (const Entry& e : *list) {
            const std::string p = dir + "/" + e.name;
            std::error_code ec;
            const auto size = fs::file_size(p, ec);
            if (ec) throw Error(p + ": missing (the checkpoint recorded " + std::to_string(e.bytes) + " bytes)" + again);
            const bool appended = list == &appended_;
            if (size < e.bytes || (!appended && size != e.bytes))
                throw Error(p + ": " + std::to_string(size) + " bytes, the checkpoint recorded " + std::to_string(e.bytes) + again);
            std::uint64_t h = 0;
            if (!hashFilePrefix(p, e.bytes, h) || h != e.hash)
                throw Error(p + ": " + (appended ? "its first " + std::to_string(e.bytes) + " bytes differ" : std::string("differs")) +
                            " from the checkpoint's record (checksum)" + again);
        }
    for (const Entry& e : appended_) fs::resize_file(dir + "/" + e.name, e.bytes);  // rows after the checkpoint
    for (const char* folder : kSnapshotFolders) {
        if (!fs::is_directory(dir + "/" + folder)) continue;
        std::vector<fs::path> later;
        for (const auto& f : fs::directory_iterator(dir + "/" + folder)) {
            const std::string name = std::string(folder) + "/" + f.path().filename().string();
            const bool listed = std::binary_search(written_.begin(), written_.end(), Entry{name, 0, 0},
                                                   [](const Entry& a, const Entry& b) { return a.name < b.name; });
            if (isSnapshotOutput(name) && !listed) later.push_back(f.path());
        }
        for (const auto& p : later) fs::remove(p);
    }
    for (const auto& [name, text] : rewritten_) {
        AtomicFile out(dir + "/" + name);
        writeText(out.tempPath(), text);
        out.commit();
    }
}

}  // namespace lsgrain
