// PeriodicBroadPhase: candidate pairs in a periodic cell (dem/periodic_cell.h). Bodies are binned
// by their cell coordinates in a grid of at least the interaction range per bin, wrapping at the
// faces, so a body meets the images of its neighbours across the boundary. A pair is (i, j, n):
// body i and the image of body j shifted by H n, n the whole-cell offset in unwrapped coordinates
// (x + H k for a body at wrapped x with image count k), which stays the same as the bodies cross
// faces. The list is kept with a Verlet skin and rebuilt when some body strayed from the mean flow
// by more than the skin allows, counting the cell's own deformation since the build. Pairs are
// sorted: deterministic. Units: m.
#pragma once
#include "lsgrain/dem/periodic_cell.h"

#include <Eigen/Core>
#include <vector>

namespace lsgrain {

struct PeriodicPair {
    int i = 0, j = 0;
    Eigen::Vector3i n = Eigen::Vector3i::Zero();
    bool operator<(const PeriodicPair& o) const;
    bool operator==(const PeriodicPair& o) const { return i == o.i && j == o.j && n == o.n; }
};

class PeriodicBroadPhase {
public:
    explicit PeriodicBroadPhase(double skin);  ///< skin > 0, m

    /// x: wrapped centres, k: their image counts, r: bounding radii. Rebuilds when needed or when
    /// `force` (returns true then). Throws lsgrain::Error when a width of the cell is below the
    /// minimum-image width 2 r_max + skin, where the largest body would reach its own image (the
    /// message names both). A body may meet several images of one partner: each is a pair.
    bool update(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3i>& k, const std::vector<double>& r,
                const PeriodicCell& cell, bool force = false);
    const std::vector<PeriodicPair>& pairs() const { return pairs_; }
    long rebuilds() const { return rebuilds_; }
    double skin() const { return skin_; }

    /// The state at the last build (for checkpoints): cell coordinates of the unwrapped centres,
    /// the cell's H then, the pairs.
    const std::vector<Eigen::Vector3d>& buildFractions() const { return s0_; }
    const Eigen::Matrix3d& buildCell() const { return H0_; }
    void restore(std::vector<Eigen::Vector3d> s0, const Eigen::Matrix3d& H0, std::vector<PeriodicPair> pairs, long rebuilds);

private:
    void rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3i>& k, const std::vector<double>& r,
                 const PeriodicCell& cell);
    double skin_;
    std::vector<Eigen::Vector3d> s0_;
    Eigen::Matrix3d H0_ = Eigen::Matrix3d::Identity();
    std::vector<PeriodicPair> pairs_;
    long rebuilds_ = 0;
};

/// Throws lsgrain::Error when a width of the cell is below 2 rMax + skin, m.
void checkMinimumImage(const PeriodicCell& cell, double rMax, double skin);

}  // namespace lsgrain
