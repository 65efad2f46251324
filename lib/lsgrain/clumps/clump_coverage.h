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

namespace lsgrain {

class ClumpCoverage {
public:
    /// The union lives in `box` (index space of the grid, voxel size h m).
    ClumpCoverage(const openvdb::CoordBBox& box, double voxel, double epsilonVoxels);

    double gain(const SphereCandidate& s) const;  ///< voxels of volume s would add
    void add(const SphereCandidate& s);
    double volume() const;                        ///< m^3
    /// Principal moments about the centroid, ascending, kg m^2 (voxels' own cube moment included).
    Eigen::Vector3d principalMoments(double density) const;

private:
    template <class F> void forEachVoxel(const SphereCandidate& s, F&& f) const;

    DenseField phi_;  ///< voxels
    double voxel_;
    MassWeightTable weight_;
    double reach_;
    double s0_ = 0, s1_[3] = {0, 0, 0}, s2_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

}  // namespace lsgrain
