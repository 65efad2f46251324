#include "lsgrain/dem/body_states.h"

#include "lsgrain/error.h"
#include "lsgrain/io/input_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace lsgrain {

std::vector<Body> readBodyStates(const std::string& path)
{
    checkInputFile(path);
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read");
    std::string line;
    if (!std::getline(in, line)) throw Error(path + ": empty");
    std::map<std::string, int> col;
    {
        std::stringstream ss(line);
        std::string name;
        for (int k = 0; std::getline(ss, name, ','); ++k) {
            while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
            col[name] = k;
        }
    }
    for (const char* need : {"x", "y", "z", "qw", "qx", "qy", "qz"})
        if (!col.count(need)) throw Error(path + ": no column '" + need + "'");
    std::vector<Body> out;
    for (int row = 2; std::getline(in, line); ++row) {
        if (line.find_first_not_of(" \r") == std::string::npos) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
        auto get = [&](const std::string& name, double fallback) {
            const auto it = col.find(name);
            if (it == col.end()) return fallback;
            if (it->second >= int(f.size())) throw Error(path + ":" + std::to_string(row) + ": missing value for '" + name + "'");
            char* end = nullptr;
            const double v = std::strtod(f[std::size_t(it->second)].c_str(), &end);
            if (end == f[std::size_t(it->second)].c_str() || !std::isfinite(v))
                throw Error(path + ":" + std::to_string(row) + ": bad number for '" + name + "'");
            return v;
        };
        Body b;
        b.x = Eigen::Vector3d(get("x", 0), get("y", 0), get("z", 0));
        b.q = Eigen::Quaterniond(get("qw", 0), get("qx", 0), get("qy", 0), get("qz", 0));
        if (!(b.q.norm() > 1e-12)) throw Error(path + ":" + std::to_string(row) + ": zero quaternion");
        b.q.normalize();
        b.v = Eigen::Vector3d(get("vx", 0), get("vy", 0), get("vz", 0));
        b.w = Eigen::Vector3d(get("wx", 0), get("wy", 0), get("wz", 0));
        b.shape = int(get("shape", 0));
        out.push_back(b);
    }
    if (out.empty()) throw Error(path + ": no bodies");
    return out;
}

}  // namespace lsgrain
