#include "lsgrain/study/triaxial_study_config.h"

#include "lsgrain/critical_state.h"
#include "lsgrain/error.h"
#include "lsgrain/triaxial/effective_config.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <toml++/toml.h>

namespace lsgrain {

void validateStudyLevels(const std::vector<double>& levels)
{
    if (levels.empty()) throw Error("no abrasion level given");
    std::vector<double> abraded;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (!(levels[i] >= 0.0 && levels[i] < 100.0)) throw Error("abrasion level " + num(levels[i]) + " % is outside [0, 100)");
        if (i > 0 && !(levels[i] > levels[i - 1]))
            throw Error("abrasion levels must increase strictly (got " + num(levels[i - 1]) + " then " + num(levels[i]) + ")");
        if (levels[i] > 0.0) abraded.push_back(levels[i]);
    }
    if (!abraded.empty()) validateLevels(abraded);  // names unique, none named like A00.0
}

const std::vector<std::string>& triaxialStudyKeys()
{
    static const std::vector<std::string> keys = {"levels", "abrasion", "cfl", "redistance_every", "levels_at_once", "breakage", "seeds"};
    return keys;
}

void checkStudyShear(const TriaxialConfig& c)
{
    if (!(c.axialStrain >= kCriticalStateStrain))
        throw Error((c.path.empty() ? std::string("the config") : c.path) + ": shear.axial_strain: a study needs at least " + num(kCriticalStateStrain) +
                    " (its critical state is the mean over eps1 >= " + num(kCriticalStateStrain) + "), got " + num(c.axialStrain));
}

namespace {

void readStudyKey(const std::string& path, const std::string& key, const toml::node& v, TriaxialStudyConfig& s);

/// Keys the study would not use as written.
void refuseUnused(const std::string& path, const toml::table& root, const TriaxialStudyConfig& s)
{
    const auto* shapes = root.get("shapes") ? root.get("shapes")->as_table() : nullptr;
    const auto* study = root.get("study") ? root.get("study")->as_table() : nullptr;
    if (shapes && shapes->get("grid")) throw Error(path + ": shapes.grid: the study names each level's grid (A00.0, A02.5, ...): remove it");
    if (s.abrasionDir.empty()) return;
    for (const char* k : {"cfl", "redistance_every"})
        if (study && study->get(k)) throw Error(path + ": study." + k + ": applies when the study abrades, and study.abrasion reuses " + s.abrasionDir);
    for (const char* k : {"units", "resolution"})
        if (shapes && shapes->get(k)) throw Error(path + ": shapes." + k + ": applies when the study abrades, and study.abrasion reuses " + s.abrasionDir);
}

}  // namespace

TriaxialStudyConfig readTriaxialStudyConfig(const std::string& path)
{
    TriaxialStudyConfig s;
    s.triaxial = readTriaxialConfig(path, {"study"});
    const toml::table root = toml::parse_file(path);  // parsed once already: no syntax error here
    const auto* node = root.get("study");
    if (node && !node->is_table()) throw Error(path + ": study: must be a table");
    if (node)
        for (auto&& [k, v] : *node->as_table()) readStudyKey(path, std::string(k.str()), v, s);
    refuseUnused(path, root, s);
    if (s.breakage && !s.triaxial.breakage)
        throw Error(path + ": study.breakage: true needs [breakage] enabled = true (the criterion's values: strength, weibull_modulus, ...)");
    if (!s.breakage && s.triaxial.breakage)
        throw Error(path + ": breakage.enabled: a study breaks grains only with study.breakage = true");
    checkStudyShear(s.triaxial);
    return s;
}

std::string effectiveStudyConfigToml(const TriaxialStudyConfig& s)
{
    std::vector<EffectiveConfigValue> v = effectiveTriaxialConfig(s.triaxial);
    const bool reused = !s.abrasionDir.empty();
    if (reused)
        for (auto& e : v)
            if (e.section == "shapes" && (e.key == "units" || e.key == "resolution")) e.value.clear(), e.note.clear(), e.unused = "study.abrasion is reused: nothing is abraded";
    v.erase(std::remove_if(v.begin(), v.end(), [](const EffectiveConfigValue& e) { return e.section == "shapes" && e.key == "grid"; }), v.end());
    auto add = [&v](const char* k, const nlohmann::json& value) { v.push_back({"study", k, value.dump(), "", ""}); };
    auto skip = [&v](const char* k, const std::string& why) { v.push_back({"study", k, "", why, ""}); };
    add("levels", s.levelsPct);
    reused ? add("abrasion", s.abrasionDir) : skip("abrasion", "not set: the study abrades the [shapes] set");
    reused ? skip("cfl", "nothing is abraded") : add("cfl", s.flow.cfl);
    reused ? skip("redistance_every", "nothing is abraded") : add("redistance_every", s.flow.redistanceEvery);
    add("levels_at_once", s.levelsAtOnce);
    add("breakage", s.breakage);
    s.seeds.empty() ? skip("seeds", "not set: one run per level with specimen.seed") : add("seeds", s.seeds);
    return "# The values this study uses, defaults included (docs/study_triaxial.md); reads back as a study config.\n"
           "# shapes.grid: each level's (A00.0, A02.5, ...)\n" +
           effectiveConfigTomlOf(v);
}

namespace {

void readStudyKey(const std::string& path, const std::string& key, const toml::node& v, TriaxialStudyConfig& s)
{
    auto fail = [&](const std::string& key, const std::string& what) -> Error { return Error(path + ": study." + key + ": " + what); };
    if (std::find(triaxialStudyKeys().begin(), triaxialStudyKeys().end(), key) == triaxialStudyKeys().end()) throw fail(key, "unknown key");
    {
        if (key == "levels") {
            const auto* a = v.as_array();
            if (!a) throw fail(key, "must be an array of numbers (%)");
            s.levelsPct.clear();
            for (auto&& x : *a) {
                const auto d = x.value<double>();
                if (!d || !std::isfinite(*d)) throw fail(key, "must be an array of numbers (%)");
                s.levelsPct.push_back(*d);
            }
            try {
                validateStudyLevels(s.levelsPct);
            } catch (const Error& e) {
                throw fail(key, e.what());
            }
        } else if (key == "abrasion") {
            const auto d = v.value<std::string>();
            if (!d || d->empty()) throw fail(key, "must be a folder name");
            std::filesystem::path p(*d);
            if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
            if (!std::filesystem::is_directory(p)) throw fail(key, p.string() + " is not a folder");
            s.abrasionDir = p.lexically_normal().string();
        } else if (key == "cfl") {
            const auto d = v.value<double>();
            if (!d || !(*d > 0.0 && *d <= 0.5)) throw fail(key, "must lie in (0, 0.5]");
            s.flow.cfl = *d;
        } else if (key == "redistance_every") {
            const auto d = v.value<std::int64_t>();
            if (!d || !v.is_integer() || *d < 1 || *d > 1000) throw fail(key, "must be an integer in [1, 1000]");
            s.flow.redistanceEvery = int(*d);
        } else if (key == "breakage") {
            if (!v.is_boolean()) throw fail(key, "must be true or false");
            s.breakage = *v.value<bool>();
        } else if (key == "seeds") {
            const auto* a = v.as_array();
            if (!a || a->empty() || a->size() > 100) throw fail(key, "must be an array of 1 to 100 integers in [0, 4294967295]");
            s.seeds.clear();
            for (auto&& x : *a) {
                const auto d = x.value<std::int64_t>();
                if (!x.is_integer() || !d || *d < 0 || *d > 4294967295LL) throw fail(key, "must be an array of 1 to 100 integers in [0, 4294967295]");
                if (std::find(s.seeds.begin(), s.seeds.end(), unsigned(*d)) != s.seeds.end()) throw fail(key, "seed " + std::to_string(*d) + " is given twice");
                s.seeds.push_back(unsigned(*d));
            }
        } else if (key == "levels_at_once") {
            const auto d = v.value<std::int64_t>();
            if (!d || !v.is_integer() || *d < 1 || *d > 64) throw fail(key, "must be an integer in [1, 64]");
            s.levelsAtOnce = int(*d);
        }
    }
}

}  // namespace

}  // namespace lsgrain
