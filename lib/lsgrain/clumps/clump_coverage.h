// ClumpCoverage: the level set of a growing union of spheres on a grid's lattice,
// phi_c = min_s (|x - c_s| - r_s) (exact outside the union, an upper bound inside), and its mass
// moments with the paper's smoothed Heaviside (A.1, bias-corrected as levelset/grid_mass.h), kept
// up to date sphere by sphere. gain() is the volume a sphere would add (voxels), add() adds it.
// Sums run in a fixed order: deterministic.
#pragma once
#include "lsgrain/clumps/dense_field.h"
#include "lsgrain/clumps/sphere_candidates.h"
#include "lsgrain/levelset/heaviside.h"

#include <Eigen/Core>
#include <algorithm>

namespace lsgrain {

/// The index box of the voxels a candidate could still add (ClumpCoverage::gain).
struct GainBox {
    bool seen = false;  ///< false: never evaluated (the whole ball)
    int lo[3] = {1 << 30, 1 << 30, 1 << 30}, hi[3] = {-1, -1, -1};
    void include(int i, int j, int k)
    {
        lo[0] = std::min(lo[0], i), lo[1] = std::min(lo[1], j), lo[2] = std::min(lo[2], k);
        hi[0] = std::max(hi[0], i), hi[1] = std::max(hi[1], j), hi[2] = std::max(hi[2], k);
    }
};

class ClumpCoverage {
public:
    /// The union lives in `box` (index space of the grid, voxel size h m).
    ClumpCoverage(const openvdb::CoordBBox& box, double voxel, double epsilonVoxels);

    /// Voxels of volume s would add; `box` (optional) is narrowed to where it still could.
    double gain(const SphereCandidate& s, GainBox* box = nullptr) const;
    void add(const SphereCandidate& s);
    double volume() const;                        ///< m^3
    /// Principal moments about the centroid, ascending, kg m^2 (voxels' own cube moment included).
    Eigen::Vector3d principalMoments(double density) const;

private:
    template <class F> void forEachVoxel(const SphereCandidate& s, F&& f) const;
    std::size_t brick(int j, int k) const { return (std::size_t(k) * phi_.ny + j) * bricksPerRow_; }

    DenseField phi_;  ///< voxels
    double voxel_;
    MassWeightTable weight_;
    double reach_;
    int bricksPerRow_;             ///< bricks: 8 voxels of a row (x)
    std::vector<float> brickMax_;  ///< the largest phi_ of each brick
    double s0_ = 0, s1_[3] = {0, 0, 0}, s2_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

}  // namespace lsgrain
