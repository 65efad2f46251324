#include "lsgrain/triaxial/triaxial_config.h"

#include "lsgrain/error.h"
#include "lsgrain/io/input_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <toml++/toml.h>

namespace lsgrain {
namespace {

struct Reader {
    std::string file;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const { throw Error(file + ": " + key + ": " + what); }

    void onlyKeys(const toml::table& t, const std::string& prefix, const std::set<std::string>& keys) const
    {
        for (auto&& [k, v] : t)
            if (!keys.count(std::string(k.str()))) fail(prefix + std::string(k.str()), "unknown key");
    }
    double num(const toml::table& t, const std::string& sect, const char* key, double def, double lo, double hi, bool openLo = false) const
    {
        const auto* n = t.get(key);
        if (!n) return def;
        const auto v = n->value<double>();
        if (!v || !std::isfinite(*v)) fail(sect + key, "must be a number");
        if (*v < lo || *v > hi || (openLo && *v == lo))
            fail(sect + key, "must lie in " + std::string(openLo ? "(" : "[") + lsgrain::num(lo) + ", " + lsgrain::num(hi) + "], got " + lsgrain::num(*v));
        return *v;
    }
    long integer(const toml::table& t, const std::string& sect, const char* key, long def, long lo, long hi) const
    {
        const auto* n = t.get(key);
        if (!n) return def;
        const auto v = n->value<std::int64_t>();
        if (!v || !n->is_integer()) fail(sect + key, "must be an integer");
        if (*v < lo || *v > hi) fail(sect + key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(*v));
        return long(*v);
    }
    std::string text(const toml::table& t, const std::string& sect, const char* key, const std::string& def, const std::set<std::string>& allowed) const
    {
        const auto* n = t.get(key);
        if (!n) return def;
        const auto v = n->value<std::string>();
        if (!v) fail(sect + key, "must be a string");
        if (!allowed.empty() && !allowed.count(*v)) fail(sect + key, "unknown value '" + *v + "'");
        return *v;
    }
    const toml::table& table(const toml::table& root, const char* name) const
    {
        static const toml::table empty;
        const auto* n = root.get(name);
        if (!n) return empty;
        if (!n->is_table()) fail(name, "must be a table");
        return *n->as_table();
    }
};

TriaxialConfig buildConfig(const toml::table& root, const std::string& path, const std::vector<std::string>& extraTables);

TriaxialConfig readConfig(const std::string& path, const std::vector<std::string>& extraTables)
{
    std::error_code ec;
    // toml++ reads a folder as an empty table ("shapes.files ... required"): name it (issue 19).
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a TOML config");
    checkInputFile(path);
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        if (!std::filesystem::exists(path)) throw Error(path + ": cannot read");
        if (!std::ifstream(path)) throw Error(path + ": cannot read (permission?)");
        throw Error(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
    }
    return buildConfig(root, path, extraTables);
}

TriaxialConfig buildConfig(const toml::table& root, const std::string& path, const std::vector<std::string>& extraTables)
{
    const Reader r{path};
    TriaxialConfig c;
    c.path = path;
    std::set<std::string> tables{"shapes", "contact", "specimen", "isotropic", "shear", "servo", "integration", "output"};
    tables.insert(extraTables.begin(), extraTables.end());
    r.onlyKeys(root, "", tables);
    const auto dir = std::filesystem::path(path).parent_path();
    {
        const auto& t = r.table(root, "shapes");
        r.onlyKeys(t, "shapes.", {"files", "grid", "copies", "count", "scale", "density", "nodes", "resolution", "units"});
        c.grid = r.text(t, "shapes.", "grid", "", {});
        const auto* f = t.get("files");
        if (!f || !f->is_array()) r.fail("shapes.files", "a list of mesh or .vdb files is required");
        for (auto&& e : *f->as_array()) {
            const auto s = e.value<std::string>();
            if (!s) r.fail("shapes.files", "entries must be strings");
            const std::filesystem::path p(*s), full = (p.is_absolute() ? p : dir / p).lexically_normal();
            if (std::filesystem::is_directory(full)) {  // a folder: its meshes and .vdb files, sorted
                std::vector<std::string> found;
                for (const auto& e : std::filesystem::directory_iterator(full)) {
                    std::string ext = e.path().extension().string();
                    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
                    const bool mesh = ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off";
                    if (e.is_regular_file() && (ext == ".vdb" || (mesh && c.grid.empty())))  // with a grid name: the .vdb files
                        found.push_back(e.path().string());
                }
                std::sort(found.begin(), found.end());
                if (found.empty()) r.fail("shapes.files", full.string() + " holds no mesh or .vdb file");
                c.files.insert(c.files.end(), found.begin(), found.end());
            } else {
                c.files.push_back(full.string());
            }
        }
        if (c.files.empty()) r.fail("shapes.files", "the shape library is empty");
        c.copies = int(r.integer(t, "shapes.", "copies", 1, 1, kMaxTriaxialBodies));
        // A positive whole number, at most kMaxTriaxialBodies (issue 19: 1e7 ran silently for minutes).
        c.count = int(r.integer(t, "shapes.", "count", 0, 1, kMaxTriaxialBodies));
        if (c.count == 0 && double(c.copies) * double(c.files.size()) > kMaxTriaxialBodies)
            r.fail("shapes.copies", std::to_string(c.files.size()) + " shapes x " + std::to_string(c.copies) + " copies is above the maximum of " +
                                        std::to_string(kMaxTriaxialBodies) + " bodies");
        c.scale = r.num(t, "shapes.", "scale", 1, 0, 1e6, true);
        c.density = r.num(t, "shapes.", "density", 2700, 0, 1e5, true);
        c.nodes = int(r.integer(t, "shapes.", "nodes", 2000, 10, 1000000));
        c.resolution = int(r.integer(t, "shapes.", "resolution", 50, 8, 1000));
        c.units = r.text(t, "shapes.", "units", "m", {"m", "cm", "mm"});
    }
    {
        const auto& t = r.table(root, "contact");
        r.onlyKeys(t, "contact.", {"mode", "kn", "ks", "kn_area", "ks_area", "damping_ratio", "restitution", "friction", "wall_friction"});
        const std::string mode = r.text(t, "contact.", "mode", "node", {"node", "traction", "deepest"});
        c.law.mode = mode == "traction" ? LinearLawParams::Mode::traction : mode == "deepest" ? LinearLawParams::Mode::deepest : LinearLawParams::Mode::node;
        c.law.kn = r.num(t, "contact.", "kn", 4e6, 0, 1e15, true);
        c.law.ks = r.num(t, "contact.", "ks", c.law.kn, 0, 1e15);
        c.law.knArea = r.num(t, "contact.", "kn_area", 0, 0, 1e20);
        c.law.ksArea = r.num(t, "contact.", "ks_area", c.law.knArea, 0, 1e20);
        if (c.law.mode == LinearLawParams::Mode::traction && !(c.law.knArea > 0)) r.fail("contact.kn_area", "required (N/m^3) in traction mode");
        c.law.dampingRatio = r.num(t, "contact.", "damping_ratio", 0, 0, 0.999);
        c.law.restitution = r.num(t, "contact.", "restitution", 0, 0, 1);
        c.friction = r.num(t, "contact.", "friction", 0.5, 0, 10);
        c.wallFriction = r.num(t, "contact.", "wall_friction", 0, 0, 10);
    }
    {
        const auto& t = r.table(root, "specimen");
        r.onlyKeys(t, "specimen.", {"solid_fraction", "seed"});
        c.solidFraction = r.num(t, "specimen.", "solid_fraction", 0.1, 0, 0.3, true);
        c.seed = unsigned(r.integer(t, "specimen.", "seed", 1, 0, 4294967295L));
    }
    {
        const auto& t = r.table(root, "isotropic");
        r.onlyKeys(t, "isotropic.", {"stress", "tolerance", "kinetic_ratio", "max_steps"});
        c.confining = r.num(t, "isotropic.", "stress", 1e5, 0, 1e10, true);
        c.stressTolerance = r.num(t, "isotropic.", "tolerance", 0.01, 0, 0.5, true);
        c.kineticRatio = r.num(t, "isotropic.", "kinetic_ratio", 1e-10, 0, 1, true);
        c.maxCompressionSteps = r.integer(t, "isotropic.", "max_steps", 2000000, 1, 1000000000000L);
    }
    {
        const auto& t = r.table(root, "shear");
        r.onlyKeys(t, "shear.", {"strain_rate", "axial_strain"});
        c.strainRate = r.num(t, "shear.", "strain_rate", 0.01, 0, 1e3, true);
        c.axialStrain = r.num(t, "shear.", "axial_strain", 0.55, 0, 0.9);
    }
    {
        const auto& t = r.table(root, "servo");
        r.onlyKeys(t, "servo.", {"alpha", "max_speed"});
        c.servoAlpha = r.num(t, "servo.", "alpha", 0.05, 0, 1, true);
        c.servoMaxSpeed = r.num(t, "servo.", "max_speed", 0.05, 0, 100, true);
    }
    {
        const auto& t = r.table(root, "integration");
        r.onlyKeys(t, "integration.", {"time_step_factor", "local_damping", "density_scaling"});
        c.timeStepFactor = r.num(t, "integration.", "time_step_factor", 0.2, 0, 1.9, true);
        c.localDamping = r.num(t, "integration.", "local_damping", 0.2, 0, 0.99);
        c.densityScaling = r.num(t, "integration.", "density_scaling", 1, 0, 1e12, true);
    }
    {
        const auto& t = r.table(root, "output");
        r.onlyKeys(t, "output.", {"every", "vtk_every", "checkpoint_every", "contacts_every"});
        c.outputEvery = r.integer(t, "output.", "every", 1000, 1, 1000000000L);
        c.vtkEvery = r.integer(t, "output.", "vtk_every", 0, 0, 1000000000L);
        c.checkpointEvery = r.integer(t, "output.", "checkpoint_every", 20000, 1, 1000000000L);
        c.contactsEvery = r.integer(t, "output.", "contacts_every", 0, 0, 1000000000L);
    }
    return c;
}

}  // namespace

TriaxialConfig readTriaxialConfig(const std::string& path, const std::vector<std::string>& extraTables)
{
    try {
        return readConfig(path, extraTables);
    } catch (const std::filesystem::filesystem_error& e) {  // e.g. an unreadable folder in shapes.files (issue 19)
        throw Error(path + ": " + (e.path1().empty() ? std::string() : e.path1().string() + ": ") + e.code().message());
    }
}

TriaxialConfig readTriaxialConfigText(const std::string& text, const std::string& name, const std::vector<std::string>& extraTables)
{
    toml::table root;
    try {
        root = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw Error(name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
    }
    try {
        return buildConfig(root, name, extraTables);
    } catch (const std::filesystem::filesystem_error& e) {
        throw Error(name + ": " + (e.path1().empty() ? std::string() : e.path1().string() + ": ") + e.code().message());
    }
}

}  // namespace lsgrain
