#include "lsgrain/generate/superellipsoid.h"

#include "lsgrain/error.h"

#include <cmath>

namespace lsgrain {

Mesh superellipsoidMesh(const Eigen::Vector3d& h, double e1, double e2, int segments)
{
    if (!(h.minCoeff() > 0 && h.allFinite())) throw Error("superellipsoid: half-extents must be positive (m)");
    if (!(e1 > 0 && e1 <= 2 && e2 > 0 && e2 <= 2)) throw Error("superellipsoid: epsilons must lie in (0, 2]");
    if (segments < 8) throw Error("superellipsoid: at least 8 segments");
    auto pw = [](double v, double e) { return std::copysign(std::pow(std::abs(v), e), v); };
    const int rows = segments / 2;
    Mesh m;
    m.vertices.push_back(Eigen::Vector3d(0, 0, -h.z()));  // south pole
    for (int i = 1; i < rows; ++i) {
        const double eta = -M_PI / 2 + M_PI * i / rows;
        for (int j = 0; j < segments; ++j) {
            const double om = -M_PI + 2 * M_PI * j / segments;
            const double ce = pw(std::cos(eta), e2);
            m.vertices.push_back(Eigen::Vector3d(h.x() * ce * pw(std::cos(om), e1), h.y() * ce * pw(std::sin(om), e1),
                                                 h.z() * pw(std::sin(eta), e2)));
        }
    }
    m.vertices.push_back(Eigen::Vector3d(0, 0, h.z()));  // north pole
    const int north = int(m.vertices.size()) - 1;
    auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j) {
        m.triangles.push_back({0, at(1, j + 1), at(1, j)});
        for (int i = 1; i + 1 < rows; ++i) {
            m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
        m.triangles.push_back({north, at(rows - 1, j), at(rows - 1, j + 1)});
    }
    if (signedVolume(m) < 0) flipWinding(m);
    return m;
}

}  // namespace lsgrain
