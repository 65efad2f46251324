// BroadPhase: candidate body pairs for LS-DEM: bounding spheres binned in a
// uniform cell grid, pairs kept with a Verlet skin, and the list rebuilt only when some body has
// moved more than half the skin since the last build (then no pair can have come within contact
// range unseen). Pairs (i < j) in a fixed order: deterministic. Units: m.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace lsgrain {

class BroadPhase {
public:
    /// skin > 0, m: extra gap kept in the list.
    explicit BroadPhase(double skin);

    /// Pairs whose bounding spheres (centres x, radii r) are within the skin of touching, for the
    /// current positions; rebuilds the list when needed or when `force` (returns true then).
    bool update(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r, bool force = false);
    const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
    long rebuilds() const { return rebuilds_; }
    double skin() const { return skin_; }
    /// Positions at the last build and the pair list (for checkpoints).
    const std::vector<Eigen::Vector3d>& buildPositions() const { return x0_; }
    void restore(std::vector<Eigen::Vector3d> x0, std::vector<std::pair<int, int>> pairs, long rebuilds)
    {
        x0_ = std::move(x0), pairs_ = std::move(pairs), rebuilds_ = rebuilds;
    }

private:
    void rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r);
    double skin_;
    std::vector<Eigen::Vector3d> x0_;  // positions at the last build
    std::vector<std::pair<int, int>> pairs_;
    long rebuilds_ = 0;
};

}  // namespace lsgrain
