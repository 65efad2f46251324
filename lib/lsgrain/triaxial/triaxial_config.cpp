#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/shape_set.h"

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

constexpr double kMaxShapeDensity = 1e12;  // kg/m^3, the limit dem/shape.cpp checks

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
    // toml++ reads a folder as an empty table ("shapes.files ... required"): name it.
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

std::set<std::string> keysOf(const std::string& section)
{
    for (const auto& s : triaxialConfigKeys())
        if (s.name == section) return {s.keys.begin(), s.keys.end()};
    return {};
}

bool isVdb(const std::string& f)
{
    std::string ext = std::filesystem::path(f).extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return ext == ".vdb";
}

std::vector<std::string> shapeFiles(const Reader& r, const toml::table& t, const std::filesystem::path& dir, const std::string& grid)
{
    std::vector<std::string> files;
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
                if (e.is_regular_file() && (ext == ".vdb" || (mesh && grid.empty())))  // with a grid name: the .vdb files
                    found.push_back(e.path().string());
            }
            std::sort(found.begin(), found.end());
            if (found.empty()) r.fail("shapes.files", full.string() + " holds no mesh or .vdb file");
            files.insert(files.end(), found.begin(), found.end());
        } else {
            files.push_back(full.string());
        }
    }
    if (files.empty()) r.fail("shapes.files", "the shape library is empty");
    return files;
}

void readShapes(const Reader& r, const toml::table& t, const std::filesystem::path& dir, TriaxialConfig& c)
{
    c.grid = r.text(t, "shapes.", "grid", "", {});
    if (t.get("set")) {  // a shape-set file: the files with a scale each
        if (t.get("files")) r.fail("shapes.files", "give shapes.set or shapes.files, not both");
        if (t.get("scale")) r.fail("shapes.scale", "shapes.set gives each shape its own scale");
        const auto s = t.get("set")->value<std::string>();
        if (!s || s->empty()) r.fail("shapes.set", "must be the name of a shape-set file (CSV: file,scale)");
        const std::filesystem::path p(*s);
        c.shapeSet = (p.is_absolute() ? p : dir / p).lexically_normal().string();
        const ShapeSet set = readShapeSet(c.shapeSet);
        c.files = set.files, c.fileScales = set.scales;
    } else {
        c.files = shapeFiles(r, t, dir, c.grid);
    }
    const bool anyVdb = std::any_of(c.files.begin(), c.files.end(), isVdb);
    const bool anyMesh = !std::all_of(c.files.begin(), c.files.end(), isVdb);
    // A value the run would not use is refused, not dropped.
    // A path without extension that does not exist yet (a folder still to be abraded) may hold .vdb files.
    const bool maybeVdbFolder = std::any_of(c.files.begin(), c.files.end(), [](const std::string& f) {
        return std::filesystem::path(f).extension().empty() && !std::filesystem::exists(f);
    });
    if (t.get("grid") && !anyVdb && !maybeVdbFolder) r.fail("shapes.grid", "names a grid of .vdb files, and shapes.files has none");
    for (const char* k : {"units", "resolution"})
        if (t.get(k) && !anyMesh) r.fail(std::string("shapes.") + k, "applies to meshes, and shapes.files has only .vdb files");
    if (t.get("copies") && t.get("count")) r.fail("shapes.count", "give shapes.count (bodies in all) or shapes.copies (bodies per shape), not both");
    c.copies = int(r.integer(t, "shapes.", "copies", 1, 1, kMaxTriaxialBodies));
    c.count = int(r.integer(t, "shapes.", "count", 0, 1, kMaxTriaxialBodies));
    if (c.count == 0 && double(c.copies) * double(c.files.size()) > kMaxTriaxialBodies)
        r.fail("shapes.copies", std::to_string(c.files.size()) + " shapes x " + std::to_string(c.copies) + " copies is above the maximum of " +
                                    std::to_string(kMaxTriaxialBodies) + " bodies");
    c.scale = r.num(t, "shapes.", "scale", 1, 0, 1e6, true);
    c.density = r.num(t, "shapes.", "density", kDefaultDensity, 0, 1e5, true);
    c.nodes = int(r.integer(t, "shapes.", "nodes", 2000, 10, 1000000));
    c.resolution = int(r.integer(t, "shapes.", "resolution", 50, 8, 1000));
    c.units = r.text(t, "shapes.", "units", "m", {"m", "cm", "mm"});
}

/// The smallest restitution a d^2 contact reaches with zeta < 1 (dem/contact_law.h), computed once.
double lowestQuadraticRestitution()
{
    static const double e = restitutionQuadratic(0.999);
    return e;
}

void readContact(const Reader& r, const toml::table& t, TriaxialConfig& c)
{
    using Mode = LinearLawParams::Mode;
    const std::string mode = r.text(t, "contact.", "mode", "node", {"node", "traction", "deepest"});
    c.law.mode = mode == "traction" ? Mode::traction : mode == "deepest" ? Mode::deepest : Mode::node;
    const bool traction = c.law.mode == Mode::traction;
    for (const char* k : {"kn_area", "ks_area"})
        if (t.get(k) && !traction) r.fail(std::string("contact.") + k, "applies to mode = \"traction\" only (the mode is \"" + mode + "\")");
    if (t.get("ks") && traction) r.fail("contact.ks", "does not apply to mode = \"traction\" (ks_area sets its tangential stiffness)");
    if (t.get("damping_ratio") && t.get("restitution"))
        r.fail("contact.damping_ratio", "give contact.restitution or contact.damping_ratio, not both (restitution sets the damping ratio)");
    c.law.kn = r.num(t, "contact.", "kn", 4e6, 0, 1e15, true);
    c.law.ks = r.num(t, "contact.", "ks", c.law.kn, 0, 1e15, true);  // 0: no tangential force at all
    c.law.knArea = r.num(t, "contact.", "kn_area", 0, 0, 1e20, true);
    c.law.ksArea = r.num(t, "contact.", "ks_area", c.law.knArea, 0, 1e20, true);
    if (traction && !(c.law.knArea > 0)) r.fail("contact.kn_area", "required (N/m^3) in traction mode");
    c.law.dampingRatio = r.num(t, "contact.", "damping_ratio", 0, 0, 0.999);
    c.law.restitution = r.num(t, "contact.", "restitution", 0, 0, 1, true);  // 0 would need zeta = 1
    if (c.law.restitution > 0 && c.law.mode != Mode::deepest && c.law.restitution < lowestQuadraticRestitution())
        r.fail("contact.restitution", "must be at least " + lsgrain::num(lowestQuadraticRestitution()) + " in mode \"" + mode +
                                          "\" (a d^2 contact with a damping ratio below 1), got " + lsgrain::num(c.law.restitution));
    c.friction = r.num(t, "contact.", "friction", 0.5, 0, 10);
    c.wallFriction = r.num(t, "contact.", "wall_friction", 0, 0, 10);
}

void readProtocol(const Reader& r, const toml::table& root, TriaxialConfig& c)
{
    {
        const auto& t = r.table(root, "specimen");
        c.solidFraction = r.num(t, "specimen.", "solid_fraction", 0.1, 0, 0.3, true);
        c.seed = unsigned(r.integer(t, "specimen.", "seed", 1, 0, 4294967295L));
    }
    {
        const auto& t = r.table(root, "boundary");
        const std::string kind = r.text(t, "boundary.", "kind", "walls", {"walls", "periodic"});
        c.boundary = kind == "periodic" ? TriaxialBoundary::Periodic : TriaxialBoundary::Walls;
        if (c.periodic() && r.table(root, "contact").get("wall_friction"))
            r.fail("contact.wall_friction", "a periodic cell has no walls (boundary.kind = \"periodic\")");
    }
    {
        const auto& t = r.table(root, "isotropic");
        c.confining = r.num(t, "isotropic.", "stress", 1e5, 0, 1e10, true);
        c.stressTolerance = r.num(t, "isotropic.", "tolerance", 0.01, 0, 0.5, true);
        c.kineticRatio = r.num(t, "isotropic.", "kinetic_ratio", 1e-10, 0, 1, true);
        c.maxCompressionSteps = r.integer(t, "isotropic.", "max_steps", 2000000, 1, 1000000000000L);
    }
    {
        const auto& t = r.table(root, "shear");
        c.strainRate = r.num(t, "shear.", "strain_rate", 0.01, 0, 1e3, true);
        c.axialStrain = r.num(t, "shear.", "axial_strain", 0.55, 0, 0.9, true);  // 0: a shear of nothing
    }
    {
        const auto& t = r.table(root, "servo");
        c.servoAlpha = r.num(t, "servo.", "alpha", 0.05, 0, 1, true);
        c.servoMaxSpeed = r.num(t, "servo.", "max_speed", 0.05, 0, 100, true);
    }
    {
        const auto& t = r.table(root, "integration");
        c.timeStepFactor = r.num(t, "integration.", "time_step_factor", 0.2, 0, 1.9, true);
        c.localDamping = r.num(t, "integration.", "local_damping", 0.2, 0, 0.99);
        c.densityScaling = r.num(t, "integration.", "density_scaling", 1, 0, 1e12, true);
        // The shapes' limit (dem/shape.h), named here by the key that reaches it.
        if (!(c.density * c.densityScaling < kMaxShapeDensity))
            r.fail("integration.density_scaling", "shapes.density x density_scaling = " + lsgrain::num(c.density * c.densityScaling) +
                                                      " kg/m^3 must lie below " + lsgrain::num(kMaxShapeDensity) + " kg/m^3");
    }
    {
        const auto& t = r.table(root, "breakage");
        const auto* en = t.get("enabled");
        if (en && !en->is_boolean()) r.fail("breakage.enabled", "must be true or false");
        c.breakage = en && *en->value<bool>();
        if (!c.breakage)
            for (auto&& [k, v] : t)
                if (k.str() != "enabled") r.fail("breakage." + std::string(k.str()), "breakage.enabled is not true: the key would not be used");
        BreakageOptions& b = c.breakageOptions;
        b.criterion.strength = r.num(t, "breakage.", "strength", 2e7, 0, 1e12, true);
        b.criterion.referenceDiameter = r.num(t, "breakage.", "reference_diameter", 0.04, 0, 1e3, true);
        b.criterion.weibullModulus = r.num(t, "breakage.", "weibull_modulus", 3, 0, 100, true);
        b.criterion.seed = std::uint64_t(r.integer(t, "breakage.", "seed", 1, 0, 4294967295L));
        b.minFragmentDiameter = r.num(t, "breakage.", "min_fragment_diameter", 0, 0, 1e3);
        b.checkEvery = r.integer(t, "breakage.", "check_every", 1, 1, 1000000000L);
    }
    {
        const auto& t = r.table(root, "output");
        c.outputEvery = r.integer(t, "output.", "every", 1000, 1, 1000000000L);
        c.vtkEvery = r.integer(t, "output.", "vtk_every", 0, 0, 1000000000L);
        c.checkpointEvery = r.integer(t, "output.", "checkpoint_every", 20000, 1, 1000000000L);
        c.contactsEvery = r.integer(t, "output.", "contacts_every", 0, 0, 1000000000L);
    }
}

TriaxialConfig buildConfig(const toml::table& root, const std::string& path, const std::vector<std::string>& extraTables)
{
    const Reader r{path};
    TriaxialConfig c;
    c.path = path;
    std::set<std::string> tables(extraTables.begin(), extraTables.end());
    for (const auto& s : triaxialConfigKeys()) tables.insert(s.name);
    r.onlyKeys(root, "", tables);
    for (const auto& s : triaxialConfigKeys()) {
        // [boundary] and [breakage] are optional: walls, the paper's box, and no breakage unless they say otherwise.
        if (s.name != "shapes" && s.name != "boundary" && s.name != "breakage" && !root.get(s.name)) c.defaultedSections.push_back(s.name);
        r.onlyKeys(r.table(root, s.name.c_str()), s.name + ".", keysOf(s.name));
    }
    readShapes(r, r.table(root, "shapes"), std::filesystem::path(path).parent_path(), c);
    readContact(r, r.table(root, "contact"), c);
    readProtocol(r, root, c);
    return c;
}

}  // namespace

const std::vector<TriaxialConfigSection>& triaxialConfigKeys()
{
    static const std::vector<TriaxialConfigSection> keys = {
        {"shapes", {"files", "set", "grid", "copies", "count", "scale", "density", "nodes", "resolution", "units"}},
        {"contact", {"mode", "kn", "ks", "kn_area", "ks_area", "damping_ratio", "restitution", "friction", "wall_friction"}},
        {"specimen", {"solid_fraction", "seed"}},
        {"boundary", {"kind"}},
        {"isotropic", {"stress", "tolerance", "kinetic_ratio", "max_steps"}},
        {"shear", {"strain_rate", "axial_strain"}},
        {"servo", {"alpha", "max_speed"}},
        {"integration", {"time_step_factor", "local_damping", "density_scaling"}},
        {"output", {"every", "vtk_every", "checkpoint_every", "contacts_every"}},
        {"breakage", {"enabled", "strength", "reference_diameter", "weibull_modulus", "seed", "min_fragment_diameter", "check_every"}},
    };
    return keys;
}

TriaxialConfig readTriaxialConfig(const std::string& path, const std::vector<std::string>& extraTables)
{
    try {
        return readConfig(path, extraTables);
    } catch (const std::filesystem::filesystem_error& e) {  // e.g. an unreadable folder in shapes.files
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
