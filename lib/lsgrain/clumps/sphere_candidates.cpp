#include "lsgrain/clumps/sphere_candidates.h"

#include <cmath>
#include <tbb/parallel_for.h>

namespace lsgrain {

std::vector<SphereCandidate> sphereCandidates(const DenseField& d, double voxel, double minRadius, double ridge)
{
    std::vector<std::vector<SphereCandidate>> perSlice(std::size_t(std::max(d.nz, 0)));
    const float inv = float(1.0 / voxel);
    tbb::parallel_for(tbb::blocked_range<int>(1, std::max(1, d.nz - 1)), [&](const tbb::blocked_range<int>& rk) {
        for (int k = rk.begin(); k != rk.end(); ++k)
            for (int j = 1; j < d.ny - 1; ++j)
                for (int i = 1; i < d.nx - 1; ++i) {
                    const float r = -d.at(i, j, k) * inv;
                    if (!(r >= minRadius)) continue;
                    bool medial = true;
                    for (int dk = -1; dk <= 1 && medial; ++dk)
                        for (int dj = -1; dj <= 1 && medial; ++dj)
                            for (int di = -1; di <= 1; ++di) {
                                if (di == 0 && dj == 0 && dk == 0) continue;
                                const float rn = -d.at(i + di, j + dj, k + dk) * inv;
                                const float len = std::sqrt(float(di * di + dj * dj + dk * dk));
                                if (rn >= r + float(ridge) * len) {
                                    medial = false;
                                    break;
                                }
                            }
                    if (medial) perSlice[std::size_t(k)].push_back({i, j, k, r});
                }
    });
    std::vector<SphereCandidate> out;
    for (const auto& s : perSlice) out.insert(out.end(), s.begin(), s.end());
    return out;
}

}  // namespace lsgrain
