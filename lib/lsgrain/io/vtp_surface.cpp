#include "lsgrain/io/vtp_surface.h"

#include "lsgrain/error.h"
#include "lsgrain/io/vtp_file.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace lsgrain {

void writeVtpSurface(const std::string& path, const Mesh& mesh,
                     const std::vector<std::pair<std::string, std::vector<double>>>& pointArrays)
{
    VtpFile f;
    std::vector<double> xyz;
    xyz.reserve(3 * mesh.vertices.size());
    for (const auto& v : mesh.vertices) xyz.insert(xyz.end(), {v[0], v[1], v[2]});
    f.points(std::move(xyz));
    std::vector<std::int64_t> conn, offs;
    conn.reserve(3 * mesh.triangles.size());
    offs.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        conn.insert(conn.end(), {std::int64_t(t[0]), std::int64_t(t[1]), std::int64_t(t[2])});
        offs.push_back(std::int64_t(conn.size()));
    }
    f.polys(std::move(conn), std::move(offs));
    for (const auto& [name, values] : pointArrays) {
        if (values.size() != mesh.vertices.size())
            throw Error(path + ": array '" + name + "' has " + std::to_string(values.size()) + " values for " +
                        std::to_string(mesh.vertices.size()) + " vertices");
        std::vector<double> v = values;
        for (double& x : v)
            if (std::isinf(x)) x = std::numeric_limits<double>::quiet_NaN();
        f.pointData(name, std::move(v));
    }
    f.write(path);
}

}  // namespace lsgrain
