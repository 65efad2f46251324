#include "lsgrain/study/triaxial_study_config.h"

#include "lsgrain/error.h"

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

TriaxialStudyConfig readTriaxialStudyConfig(const std::string& path)
{
    TriaxialStudyConfig s;
    s.triaxial = readTriaxialConfig(path, {"study"});
    const toml::table root = toml::parse_file(path);  // parsed once already: no syntax error here
    const auto* node = root.get("study");
    if (!node) return s;
    auto fail = [&](const std::string& key, const std::string& what) -> Error { return Error(path + ": study." + key + ": " + what); };
    if (!node->is_table()) throw Error(path + ": study: must be a table");
    for (auto&& [k, v] : *node->as_table()) {
        const std::string key(k.str());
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
        } else if (key == "levels_at_once") {
            const auto d = v.value<std::int64_t>();
            if (!d || !v.is_integer() || *d < 1 || *d > 64) throw fail(key, "must be an integer in [1, 64]");
            s.levelsAtOnce = int(*d);
        } else {
            throw fail(key, "unknown key");
        }
    }
    return s;
}

}  // namespace lsgrain
