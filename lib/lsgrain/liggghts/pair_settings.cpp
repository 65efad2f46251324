#include "lsgrain/liggghts/pair_lsgrain.h"

#include "lsgrain/error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace lsgrain {
namespace {

bool yesNo(const std::string& key, const std::string& v)
{
    if (v == "yes") return true;
    if (v == "no") return false;
    throw Error("pair_style lsgrain: " + key + " must be yes or no, not '" + v + "'");
}

}  // namespace

LiggghtsPairSettings parsePairSettings(const std::vector<std::string>& a)
{
    LiggghtsPairSettings s;
    bool haveKn = false, haveKs = false, haveLaw = false;
    for (std::size_t k = 0; k < a.size(); k += 2) {
        const std::string& key = a[k];
        if (k + 1 >= a.size()) throw Error("pair_style lsgrain: keyword '" + key + "' needs a value");
        const std::string& v = a[k + 1];
        auto number = [&](double lo) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (v.empty() || *end || !std::isfinite(x) || !(x >= lo))
                throw Error("pair_style lsgrain: " + key + " must be a number >= " + num(lo) + ", not '" + v + "'");
            return x;
        };
        if (key == "library") s.library = v;
        else if (key == "grid") s.grid = v;
        else if (key == "density") s.density = number(1e-300);
        else if (key == "nodes") s.nodes = int(number(1));
        else if (key == "scale") s.scale = number(1e-300);
        else if (key == "margin") s.margin = number(0);
        else if (key == "friction") s.friction = number(0);
        else if (key == "both_directions") s.bothDirections = yesNo(key, v);
        else if (key == "set_atoms") s.setAtoms = yesNo(key, v);
        else if (key == "no_attraction") s.law.noAttraction = yesNo(key, v);
        else if (key == "kn") s.law.kn = number(0), haveKn = true;
        else if (key == "ks") s.law.ks = number(0), haveKs = true;
        else if (key == "kn_area") s.law.knArea = number(0);
        else if (key == "ks_area") s.law.ksArea = number(0);
        else if (key == "restitution") s.law.restitution = number(1e-300);
        else if (key == "damping_ratio") s.law.dampingRatio = number(0);
        else if (key == "law") {
            haveLaw = true;
            if (v == "node") s.law.mode = LinearLawParams::Mode::node;
            else if (v == "traction") s.law.mode = LinearLawParams::Mode::traction;
            else if (v == "deepest") s.law.mode = LinearLawParams::Mode::deepest;
            else throw Error("pair_style lsgrain: law must be node, traction or deepest, not '" + v + "'");
        } else
            throw Error("pair_style lsgrain: unknown keyword '" + key + "'");
    }
    if (s.library.empty()) throw Error("pair_style lsgrain: 'library FILE' is required");
    if (!(s.density > 0)) throw Error("pair_style lsgrain: 'density RHO' (kg/m^3) is required");
    if (s.nodes < 1) throw Error("pair_style lsgrain: 'nodes N' is required");
    if (!haveLaw) throw Error("pair_style lsgrain: 'law node|traction|deepest' is required");
    if (s.law.mode != LinearLawParams::Mode::traction && !(haveKn && haveKs))
        throw Error("pair_style lsgrain: 'kn' and 'ks' (N/m) are required");
    return s;
}

std::string exactNumber(double x)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

std::vector<std::string> pairSettingsArguments(const LiggghtsPairSettings& s)
{
    const LinearLawParams& p = s.law;
    const char* modes[] = {"node", "traction", "deepest"};
    std::vector<std::string> a = {"library", s.library, "density", exactNumber(s.density), "nodes", std::to_string(s.nodes), "law",
                                  modes[int(p.mode)], "kn", exactNumber(p.kn), "ks", exactNumber(p.ks), "kn_area", exactNumber(p.knArea),
                                  "ks_area", exactNumber(p.ksArea), "no_attraction", p.noAttraction ? "yes" : "no", "friction",
                                  exactNumber(s.friction), "both_directions", s.bothDirections ? "yes" : "no", "margin", exactNumber(s.margin)};
    if (p.restitution > 0) a.insert(a.end(), {"restitution", exactNumber(p.restitution)});
    else a.insert(a.end(), {"damping_ratio", exactNumber(p.dampingRatio)});
    if (!s.grid.empty()) a.insert(a.end(), {"grid", s.grid});
    if (s.scale != 1) a.insert(a.end(), {"scale", exactNumber(s.scale)});
    if (!s.setAtoms) a.insert(a.end(), {"set_atoms", "no"});
    return a;
}

std::vector<std::string> readShapeLibraryFile(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read the shape library file");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    std::vector<std::string> files;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        line.erase(0, line.find_first_not_of(" \t\r"));
        line.erase(line.find_last_not_of(" \t\r") + 1);
        if (line.empty()) continue;
        const std::filesystem::path p = std::filesystem::path(line).is_absolute() ? std::filesystem::path(line) : dir / line;
        if (!std::filesystem::is_regular_file(p))
            throw Error(path + ":" + std::to_string(n) + ": no such shape file " + p.string());
        files.push_back(p.string());
    }
    if (files.empty()) throw Error(path + ": the shape library lists no files");
    return files;
}

}  // namespace lsgrain
