#include "lsgrain/triaxial/checkpoint_guard.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"
#include "lsgrain/io/text_file.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <streambuf>
#include <vector>

namespace lsgrain {
namespace {

// "lsgtri04" (03: structs copied with their padding, no output ledger; 02: no checksum, no config block)
constexpr std::uint64_t kRunMagic = 0x6c73677472693034ull;
constexpr std::uint64_t kOlderMagics[] = {0x6c73677472693033ull, 0x6c73677472693032ull};
constexpr std::uint64_t kHeaderBytes = 24;

/// Forwards to `out`, hashing and counting what passes (the checksum without a copy of the payload).
class HashingBuf : public std::streambuf {
public:
    explicit HashingBuf(std::streambuf* out) : out_(out) {}
    std::uint64_t hash = 0xcbf29ce484222325ull, bytes = 0;

protected:
    int_type overflow(int_type c) override
    {
        if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
        const char ch = traits_type::to_char_type(c);
        return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override
    {
        hash = fnv1a64(s, std::size_t(n), hash), bytes += std::uint64_t(n);
        return out_->sputn(s, n);
    }
    int sync() override { return out_->pubsync(); }

private:
    std::streambuf* out_;
};

std::string g17(double x)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

/// "key = value" lines as (key, value).
std::vector<std::pair<std::string, std::string>> lines(const std::string& text)
{
    std::vector<std::pair<std::string, std::string>> out;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) {
        const auto eq = l.find(" = ");
        if (eq != std::string::npos) out.emplace_back(l.substr(0, eq), l.substr(eq + 3));
    }
    return out;
}

std::string shown(const std::string& v)  // 0.90000000000000002 -> 0.9
{
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    return !v.empty() && end && *end == 0 ? num(x) : "'" + v + "'";
}

/// The keys whose values differ, "key VALUE (the run has OLD)", at most three named.
std::string differences(const std::string& now, const std::string& run)
{
    const auto a = lines(now), b = lines(run);
    std::vector<std::string> diff;
    auto find = [](const std::vector<std::pair<std::string, std::string>>& v, const std::string& k) -> const std::string* {
        for (const auto& [key, value] : v)
            if (key == k) return &value;
        return nullptr;
    };
    for (const auto& [k, v] : a) {
        const std::string* old = find(b, k);
        if (!old) diff.push_back(k + " " + shown(v) + " (not in the run)");
        else if (*old != v) diff.push_back(k + " " + shown(v) + " (the run has " + shown(*old) + ")");
    }
    for (const auto& [k, v] : b)
        if (!find(a, k)) diff.push_back(k + " absent (the run has " + shown(v) + ")");
    std::string s;
    for (std::size_t i = 0; i < diff.size() && i < 3; ++i) s += (i ? ", " : "") + diff[i];
    if (diff.size() > 3) s += " and " + std::to_string(diff.size() - 3) + " more";
    return s.empty() ? "the config block" : s;
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h)
{
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

std::string resumeConfigText(const TriaxialConfig& c)
{
    std::ostringstream s;
    auto put = [&s](const char* key, const std::string& v) { s << key << " = " << v << "\n"; };
    auto putNum = [&](const char* key, double v) { put(key, g17(v)); };
    for (std::size_t i = 0; i < c.files.size(); ++i) s << "shapes.files[" << i << "] = " << c.files[i] << "\n";
    for (std::size_t i = 0; i < c.fileScales.size(); ++i) s << "shapes.set.scale[" << i << "] = " << g17(c.fileScales[i]) << "\n";
    put("shapes.grid", c.grid);
    // copies and count as the body count they give (count = 0 means shapes x copies)
    putNum("shapes.copies", c.count > 0 ? 0 : c.copies), putNum("shapes.count", c.count);
    putNum("shapes.scale", c.scale), putNum("shapes.density", c.density), putNum("shapes.nodes", c.nodes);
    putNum("shapes.resolution", c.resolution), put("shapes.units", c.units);
    const char* modes[] = {"node", "traction", "deepest"};
    put("contact.mode", modes[int(c.law.mode)]);
    putNum("contact.kn", c.law.kn), putNum("contact.ks", c.law.ks), putNum("contact.kn_area", c.law.knArea);
    putNum("contact.ks_area", c.law.ksArea), putNum("contact.damping_ratio", c.law.dampingRatio);
    putNum("contact.restitution", c.law.restitution), putNum("contact.no_attraction", c.law.noAttraction);
    putNum("contact.friction", c.friction), putNum("contact.wall_friction", c.wallFriction);
    putNum("specimen.solid_fraction", c.solidFraction), putNum("specimen.seed", c.seed);
    if (c.periodic()) put("boundary.kind", "periodic");  // walls: the text of the checkpoints before the cell
    putNum("isotropic.stress", c.confining), putNum("isotropic.tolerance", c.stressTolerance);
    putNum("isotropic.kinetic_ratio", c.kineticRatio);
    putNum("shear.strain_rate", c.strainRate);
    putNum("servo.alpha", c.servoAlpha), putNum("servo.max_speed", c.servoMaxSpeed);
    putNum("integration.time_step_factor", c.timeStepFactor), putNum("integration.local_damping", c.localDamping);
    putNum("integration.density_scaling", c.densityScaling);
    if (c.breakage) {  // (absent when off: the text of the checkpoints before breakage)
        const BreakageOptions& b = c.breakageOptions;
        putNum("breakage.strength", b.criterion.strength), putNum("breakage.reference_diameter", b.criterion.referenceDiameter);
        putNum("breakage.weibull_modulus", b.criterion.weibullModulus), putNum("breakage.seed", double(b.criterion.seed));
        putNum("breakage.min_fragment_diameter", b.minFragmentDiameter), putNum("breakage.check_every", double(b.checkEvery));
    }
    return s.str();
}

void writeTriaxialCheckpoint(const std::string& path, const TriaxialConfig& config, const std::function<void(std::ostream&)>& payload)
{
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath(), std::ios::binary);
        const std::uint64_t head[3] = {kRunMagic, 0, 0};
        f.write(reinterpret_cast<const char*>(head), sizeof head);
        HashingBuf hb(f.rdbuf());
        std::ostream p(&hb);
        const std::string text = resumeConfigText(config);
        const std::uint64_t n = text.size(), h = fnv1a64(text.data(), text.size());
        p.write(reinterpret_cast<const char*>(&n), sizeof n);
        p.write(text.data(), std::streamsize(n));
        p.write(reinterpret_cast<const char*>(&h), sizeof h);
        try {
            payload(p);
        } catch (const Error& e) {  // "simulation state: write failed": name the file
            throw Error(path + ": cannot write: " + e.what());
        }
        p.flush();
        const std::uint64_t tail[2] = {hb.bytes, hb.hash};
        f.seekp(8);
        f.write(reinterpret_cast<const char*>(tail), sizeof tail);
        if (!p) f.setstate(std::ios::badbit);  // the payload's bytes did not all reach the file
        out.close(f);
    }
    out.commit();
}

std::unique_ptr<std::istream> openTriaxialCheckpoint(const std::string& path, const TriaxialConfig& config)
{
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*f) throw Error(path + ": no checkpoint to resume from");
    std::uint64_t head[3] = {};
    f->read(reinterpret_cast<char*>(head), sizeof head);
    for (std::uint64_t old : kOlderMagics)
        if (*f && head[0] == old)
            throw Error(path + ": written by an older lsgrain (checkpoint format lsgtri0" + std::string(1, char(old & 0xff)) +
                        ", this build reads lsgtri04): run again without --resume");
    if (!*f || head[0] != kRunMagic) throw Error(path + ": not a triaxial checkpoint of this version");
    f->seekg(0, std::ios::end);
    const std::uint64_t size = std::uint64_t(f->tellg());
    if (size != kHeaderBytes + head[1])
        throw Error(path + ": corrupt or truncated (" + std::to_string(size) + " bytes, the header says " + std::to_string(kHeaderBytes + head[1]) + ")");
    f->seekg(std::streamoff(kHeaderBytes));
    std::vector<char> buf(1 << 20);
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::uint64_t left = head[1]; left > 0;) {
        const std::size_t n = std::size_t(std::min<std::uint64_t>(left, buf.size()));
        if (!f->read(buf.data(), std::streamsize(n))) throw Error(path + ": cannot read");
        h = fnv1a64(buf.data(), n, h), left -= n;
    }
    if (h != head[2]) throw Error(path + ": corrupt (checksum mismatch): the file changed after it was written");
    f->seekg(std::streamoff(kHeaderBytes));
    std::uint64_t n = 0, th = 0;
    f->read(reinterpret_cast<char*>(&n), sizeof n);
    if (!*f || n > head[1]) throw Error(path + ": corrupt (config block)");
    std::string text(std::size_t(n), '\0');
    f->read(text.data(), std::streamsize(n));
    f->read(reinterpret_cast<char*>(&th), sizeof th);
    const std::string now = resumeConfigText(config);
    if (fnv1a64(now.data(), now.size()) != th || now != text)
        throw Error((config.path.empty() ? std::string("the config") : config.path) + ": differs from the run in " + path + " on " +
                    differences(now, text) +
                    "; only output.*, shear.axial_strain and isotropic.max_steps may change on resume (docs/triaxial.md)");
    return f;
}

void writeText(const std::string& path, const std::string& text) { writeTextFile(path, text); }

}  // namespace lsgrain
