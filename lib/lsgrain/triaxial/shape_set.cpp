#include "lsgrain/triaxial/shape_set.h"

#include "lsgrain/error.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsgrain {
namespace {

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> out;
    std::string cell;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) {
        const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return out;
}

}  // namespace

ShapeSet readShapeSet(const std::string& path)
{
    std::ifstream f(path);
    if (!f) throw Error(path + ": cannot read the shape set");
    const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
    ShapeSet set;
    std::string line;
    int n = 0, fileCol = -1, scaleCol = -1;
    bool header = false;
    while (std::getline(f, line)) {
        ++n;
        const std::vector<std::string> c = splitCsv(line);
        if (c.empty() || c[0].empty() || c[0][0] == '#') continue;
        const std::string at = path + ": line " + std::to_string(n) + ": ";
        if (!header) {  // the first line that is not a comment
            header = true;
            for (std::size_t k = 0; k < c.size(); ++k) {
                if (c[k] == "file") fileCol = int(k);
                if (c[k] == "scale") scaleCol = int(k);
            }
            if (fileCol < 0 || scaleCol < 0) throw Error(at + "the header must name the columns file and scale (got '" + line + "')");
            continue;
        }
        if (int(c.size()) <= std::max(fileCol, scaleCol)) throw Error(at + "fewer columns than the header");
        const std::filesystem::path p(c[std::size_t(fileCol)]);
        const std::filesystem::path full = (p.is_absolute() ? p : dir / p).lexically_normal();
        if (!std::filesystem::is_regular_file(full)) throw Error(at + full.string() + ": no such shape file");
        const std::string& sv = c[std::size_t(scaleCol)];
        char* end = nullptr;
        const double s = std::strtod(sv.c_str(), &end);
        if (sv.empty() || *end != '\0' || !std::isfinite(s) || !(s > 0) || s > 1e6)
            throw Error(at + "scale '" + sv + "' of " + p.string() + " must be a positive number up to 1e6");
        set.files.push_back(full.string());
        set.scales.push_back(s);
    }
    if (!header) throw Error(path + ": an empty shape set (no header, no shapes)");
    if (set.files.empty()) throw Error(path + ": the shape set lists no shapes");
    return set;
}

}  // namespace lsgrain
