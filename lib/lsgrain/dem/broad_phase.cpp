#include "lsgrain/dem/broad_phase.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace lsgrain {

BroadPhase::BroadPhase(double skin) : skin_(skin)
{
    if (!(skin > 0 && std::isfinite(skin))) throw Error("broad-phase skin must be positive (m)");
}

bool BroadPhase::update(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r, bool force)
{
    if (x.size() != r.size()) throw Error("broad phase: positions and radii differ in count");
    bool stale = force || x0_.size() != x.size();
    for (std::size_t i = 0; i < x.size() && !stale; ++i) stale = (x[i] - x0_[i]).squaredNorm() > 0.25 * skin_ * skin_;
    if (!stale) return false;
    rebuild(x, r);
    return true;
}

void BroadPhase::rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r)
{
    ++rebuilds_;
    x0_ = x;
    pairs_.clear();
    if (x.empty()) return;
    // Cell edge = the largest interaction range, so partners lie in the 27 cells around a body.
    const double rMax = *std::max_element(r.begin(), r.end()), cell = 2 * rMax + skin_;
    auto cellOf = [&](const Eigen::Vector3d& p) {
        // A position beyond 2^30 cells cannot be a cell index (int overflow is UB): a blown-up run.
        if (!((p / cell).cwiseAbs().maxCoeff() < double(1 << 30)))
            throw Error("simulation blew up: a body is at (" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) +
                        ") m, beyond any specimen");
        return Eigen::Vector3i(int(std::floor(p.x() / cell)), int(std::floor(p.y() / cell)), int(std::floor(p.z() / cell)));
    };
    auto key = [](int i, int j, int k) {
        return (std::int64_t(i) & 0x1fffff) | ((std::int64_t(j) & 0x1fffff) << 21) | ((std::int64_t(k) & 0x1fffff) << 42);
    };
    std::unordered_map<std::int64_t, std::vector<int>> cells;
    for (int i = 0; i < int(x.size()); ++i) {
        const Eigen::Vector3i c = cellOf(x[i]);
        cells[key(c.x(), c.y(), c.z())].push_back(i);
    }
    for (int i = 0; i < int(x.size()); ++i) {
        const Eigen::Vector3i c = cellOf(x[i]);
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b)
                for (int d = -1; d <= 1; ++d) {
                    const auto it = cells.find(key(c.x() + a, c.y() + b, c.z() + d));
                    if (it == cells.end()) continue;
                    for (int j : it->second) {
                        if (j <= i) continue;
                        const double reach = r[i] + r[j] + skin_;
                        if ((x[i] - x[j]).squaredNorm() < reach * reach) pairs_.emplace_back(i, j);
                    }
                }
    }
    std::sort(pairs_.begin(), pairs_.end());  // fixed order whatever the hash layout
}

}  // namespace lsgrain
