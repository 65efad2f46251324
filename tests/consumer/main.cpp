// Uses only the installed headers: measure a 4 cm cube built in code (exact volume 6.4e-5 m^3).
#include <lsgrain/shape/measure.h>
#include <lsgrain/version.h>

#include <cmath>
#include <cstdio>

int main()
{
    lsgrain::LoadedMesh lm;
    lm.source = "cube";
    const double a = 0.02;
    for (int i = 0; i < 8; ++i) lm.mesh.vertices.emplace_back(i & 1 ? a : -a, i & 2 ? a : -a, i & 4 ? a : -a);
    lm.mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                         {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    lm.report.volume = lsgrain::signedVolume(lm.mesh);
    const auto r = lsgrain::measureLoadedMesh(lm, {});
    std::printf("lsgrain %s: cube volume %.6e m^3, alpha_p %.2f deg\n", LSGRAIN_VERSION, r.mass.volume, r.indices.alphaPDeg);
    // Level set rounds edges by about a voxel: 0.5 % at N = 50.
    return std::abs(r.mass.volume / (8 * a * a * a) - 1) < 0.005 ? 0 : 1;
}
