#include "lsgrain/triaxial/effective_config.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <sstream>

namespace lsgrain {
namespace {

bool isVdbPath(const std::string& f)
{
    std::string ext = std::filesystem::path(f).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return ext == ".vdb";
}

/// A double as JSON/TOML: the shortest text that reads back to it, always with a '.' or exponent.
nlohmann::json jsonReal(double v) { return nlohmann::json(v); }

const char* contactModeName(LinearLawParams::Mode m)
{
    return m == LinearLawParams::Mode::traction ? "traction" : m == LinearLawParams::Mode::deepest ? "deepest" : "node";
}

/// The damping ratio the law uses for the config's restitution (dem/contact_law.h).
double dampingFromRestitution(const LinearLawParams& p)
{
    return p.mode == LinearLawParams::Mode::deepest ? dampingRatioForRestitution(p.restitution) : dampingRatioForRestitutionQuadratic(p.restitution);
}

}  // namespace

std::vector<EffectiveConfigValue> effectiveTriaxialConfig(const TriaxialConfig& c)
{
    const bool anyVdb = std::any_of(c.files.begin(), c.files.end(), isVdbPath);
    const bool anyMesh = !std::all_of(c.files.begin(), c.files.end(), isVdbPath);
    const bool traction = c.law.mode == LinearLawParams::Mode::traction;
    const std::string mode = contactModeName(c.law.mode);
    const long bodies = c.count > 0 ? long(c.count) : long(c.copies) * long(c.files.size());
    std::vector<EffectiveConfigValue> v;
    auto use = [&v](const char* s, const char* k, const nlohmann::json& value, std::string note = "") {
        v.push_back({s, k, value.dump(), "", std::move(note)});
    };
    auto skip = [&v](const char* s, const char* k, std::string why) { v.push_back({s, k, "", std::move(why), ""}); };
    if (c.shapeSet.empty()) {
        use("shapes", "files", c.files);
        skip("shapes", "set", "not set: shapes.files");
    } else {
        use("shapes", "set", c.shapeSet, std::to_string(c.files.size()) + " shapes, each with its own scale");
        skip("shapes", "files", "from shapes.set");
    }
    anyVdb ? use("shapes", "grid", c.grid, c.grid.empty() ? "the first level set of each .vdb file" : "") : skip("shapes", "grid", "no .vdb file");
    c.count > 0 ? skip("shapes", "copies", "count is set") : use("shapes", "copies", c.copies, std::to_string(bodies) + " bodies");
    c.count > 0 ? use("shapes", "count", c.count) : skip("shapes", "count", "not set: shapes x copies = " + std::to_string(bodies) + " bodies");
    c.shapeSet.empty() ? use("shapes", "scale", jsonReal(c.scale)) : skip("shapes", "scale", "shapes.set gives each shape its scale");
    use("shapes", "density", jsonReal(c.density)), use("shapes", "nodes", c.nodes);
    anyMesh ? use("shapes", "resolution", c.resolution) : skip("shapes", "resolution", "no mesh in shapes.files");
    anyMesh ? use("shapes", "units", c.units) : skip("shapes", "units", "no mesh in shapes.files");
    use("contact", "mode", mode);
    use("contact", "kn", jsonReal(c.law.kn), traction ? "in traction mode only the kinetic-energy criterion's scale" : "");
    traction ? skip("contact", "ks", "mode \"traction\" uses ks_area") : use("contact", "ks", jsonReal(c.law.ks));
    traction ? use("contact", "kn_area", jsonReal(c.law.knArea)) : skip("contact", "kn_area", "mode \"" + mode + "\" uses kn");
    traction ? use("contact", "ks_area", jsonReal(c.law.ksArea)) : skip("contact", "ks_area", "mode \"" + mode + "\" uses ks");
    if (c.law.restitution > 0) {
        skip("contact", "damping_ratio", "set by restitution: " + num(dampingFromRestitution(c.law)));
        use("contact", "restitution", jsonReal(c.law.restitution));
    } else {
        use("contact", "damping_ratio", jsonReal(c.law.dampingRatio));
        skip("contact", "restitution", "not set: damping_ratio sets the dashpot");
    }
    use("contact", "friction", jsonReal(c.friction));
    c.periodic() ? skip("contact", "wall_friction", "a periodic cell has no walls") : use("contact", "wall_friction", jsonReal(c.wallFriction));
    use("specimen", "solid_fraction", jsonReal(c.solidFraction)), use("specimen", "seed", c.seed);
    use("boundary", "kind", c.periodic() ? "periodic" : "walls");
    use("isotropic", "stress", jsonReal(c.confining)), use("isotropic", "tolerance", jsonReal(c.stressTolerance));
    use("isotropic", "kinetic_ratio", jsonReal(c.kineticRatio)), use("isotropic", "max_steps", c.maxCompressionSteps);
    use("shear", "strain_rate", jsonReal(c.strainRate)), use("shear", "axial_strain", jsonReal(c.axialStrain));
    use("servo", "alpha", jsonReal(c.servoAlpha)), use("servo", "max_speed", jsonReal(c.servoMaxSpeed));
    use("integration", "time_step_factor", jsonReal(c.timeStepFactor)), use("integration", "local_damping", jsonReal(c.localDamping));
    use("integration", "density_scaling", jsonReal(c.densityScaling));
    use("output", "every", c.outputEvery), use("output", "vtk_every", c.vtkEvery, c.vtkEvery == 0 ? "start and end of each stage" : "");
    use("output", "checkpoint_every", c.checkpointEvery);
    use("output", "contacts_every", c.contactsEvery, c.contactsEvery == 0 ? "with each VTK snapshot" : "");
    use("breakage", "enabled", c.breakage);
    const BreakageOptions& b = c.breakageOptions;
    if (c.breakage) {
        use("breakage", "strength", jsonReal(b.criterion.strength), "Pa, octahedral shear strength q0 at reference_diameter");
        use("breakage", "reference_diameter", jsonReal(b.criterion.referenceDiameter), "m");
        use("breakage", "weibull_modulus", jsonReal(b.criterion.weibullModulus)), use("breakage", "seed", b.criterion.seed);
        use("breakage", "min_fragment_diameter", jsonReal(b.minFragmentDiameter), b.minFragmentDiameter == 0 ? "m; half the smallest grain's D_eq" : "m");
        use("breakage", "check_every", b.checkEvery, "steps");
    } else {
        for (const char* k : {"strength", "reference_diameter", "weibull_modulus", "seed", "min_fragment_diameter", "check_every"}) skip("breakage", k, "breakage is off");
    }
    return v;
}

std::string effectiveConfigTomlOf(const std::vector<EffectiveConfigValue>& values)
{
    std::ostringstream s;
    std::vector<std::string> sections;
    for (const auto& e : values)
        if (std::find(sections.begin(), sections.end(), e.section) == sections.end()) sections.push_back(e.section);
    for (const auto& sec : sections) {
        s << (&sec == &sections.front() ? "" : "\n") << "[" << sec << "]\n";
        for (const auto& e : values) {
            if (e.section != sec) continue;
            if (!e.unused.empty()) s << "# " << e.key << ": " << e.unused << "\n";
            else s << e.key << " = " << e.value << (e.note.empty() ? "" : "  # " + e.note) << "\n";
        }
    }
    return s.str();
}

std::string defaultedSectionsLine(const TriaxialConfig& c, const std::string& effectivePath)
{
    if (c.defaultedSections.empty()) return "";
    std::string names;
    for (const auto& s : c.defaultedSections) names += (names.empty() ? "[" : ", [") + s + "]";
    return (c.path.empty() ? std::string("config") : c.path) + ": " + names + " not in the file: taken from defaults (every value: " + effectivePath + ")";
}

std::string effectiveConfigToml(const TriaxialConfig& c)
{
    return "# The values this run uses, defaults included (docs/triaxial.md \"Effective config\"); reads back as a config.\n" +
           effectiveConfigTomlOf(effectiveTriaxialConfig(c));
}

std::string effectiveConfigJson(const TriaxialConfig& c)
{
    nlohmann::json j = nlohmann::json::object();
    for (const auto& e : effectiveTriaxialConfig(c))
        if (e.unused.empty()) j[e.section][e.key] = nlohmann::json::parse(e.value);
    if (c.law.restitution > 0) j["contact"]["damping_ratio_from_restitution"] = dampingFromRestitution(c.law);
    j["sections_from_defaults"] = c.defaultedSections;
    return j.dump();
}

}  // namespace lsgrain
