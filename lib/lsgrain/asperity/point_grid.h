// PointGrid: a uniform hash grid over a point set for radius and k-nearest queries (no O(n^2)
// search). Cells of a fixed edge (m); queries visit only the cells a ball overlaps.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace lsgrain {

class PointGrid {
public:
    /// `points` must outlive the grid; `cell` > 0, m (lsgrain::Error otherwise).
    PointGrid(const std::vector<Eigen::Vector3d>& points, double cell);

    /// Calls f(index, squaredDistance) for every point with |p - x| < radius.
    template<typename F>
    void forEachWithin(const Eigen::Vector3d& x, double radius, F&& f) const
    {
        const double r2 = radius * radius;
        const Eigen::Vector3i lo = cellOf(x.array() - radius), hi = cellOf(x.array() + radius);
        for (int i = lo.x(); i <= hi.x(); ++i)
            for (int j = lo.y(); j <= hi.y(); ++j)
                for (int k = lo.z(); k <= hi.z(); ++k) {
                    const auto it = cells_.find(key(i, j, k));
                    if (it == cells_.end()) continue;
                    for (std::uint32_t n = it->second.first; n < it->second.second; ++n) {
                        const int p = order_[n];
                        const double d2 = (points_[p] - x).squaredNorm();
                        if (d2 < r2) f(p, d2);
                    }
                }
    }

    /// Squared distance from x to its k-th nearest point (the point itself counts when x is one);
    /// the search ball doubles from one cell until it holds k points or every point (bounded).
    double kthSquaredDistance(const Eigen::Vector3d& x, int k) const;

private:
    Eigen::Vector3i cellOf(const Eigen::Array3d& x) const;
    static std::int64_t key(int i, int j, int k)
    {
        return (std::int64_t(i) & 0x1fffff) | ((std::int64_t(j) & 0x1fffff) << 21) | ((std::int64_t(k) & 0x1fffff) << 42);
    }
    const std::vector<Eigen::Vector3d>& points_;
    double cell_;
    double extent_ = 0;  // diagonal of the points' bounding box, m
    std::vector<int> order_;  // point indices sorted by cell
    std::unordered_map<std::int64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;  // key -> [begin, end)
};

}  // namespace lsgrain
