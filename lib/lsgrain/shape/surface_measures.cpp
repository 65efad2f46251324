#include "lsgrain/shape/surface_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lsgrain {

SurfaceMeasures surfaceMeasures(const Mesh& mesh, const Eigen::Vector3d& centroid,
                                const std::vector<Eigen::Vector3d>* normals)
{
    double area = 0.0, weighted = 0.0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
        const Eigen::Vector3d n2 = (b - a).cross(c - a);  // twice the area, outward
        const double at = 0.5 * n2.norm();
        const Eigen::Vector3d r = (a + b + c) / 3.0 - centroid;
        const double rn = r.norm();
        if (at == 0.0 || rn == 0.0) continue;
        // atan2 of |n x r| and n.r: accurate near 0 and 180 degrees.
        const Eigen::Vector3d n = normals ? (*normals)[i] : n2;
        const double angle = std::atan2(n.cross(r).norm(), n.dot(r));
        area += at;
        weighted += at * angle;
    }
    SurfaceMeasures s;
    s.area = area;
    s.alphaPDeg = area > 0.0 ? weighted / area * 180.0 / M_PI : 0.0;
    return s;
}

}  // namespace lsgrain
