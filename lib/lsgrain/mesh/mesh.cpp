#include "lsgrain/mesh/mesh.h"

#include <Eigen/Geometry>
#include <limits>

namespace lsgrain {

double signedVolume(const Mesh& mesh)
{
    // Relative to the first vertex, to limit cancellation for bodies far from the origin.
    if (mesh.vertices.empty()) return 0.0;
    const Eigen::Vector3d o = mesh.vertices.front();
    double v6 = 0.0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - o, b = mesh.vertices[t[1]] - o,
                              c = mesh.vertices[t[2]] - o;
        v6 += a.dot(b.cross(c));
    }
    return v6 / 6.0;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> boundingBox(const Mesh& mesh)
{
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const auto& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return {lo, hi};
}

void transform(Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
    for (auto& v : mesh.vertices) v = R * v + t;
}

void flipWinding(Mesh& mesh)
{
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace lsgrain
