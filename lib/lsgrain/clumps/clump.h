// Clump: an overlapping-sphere approximation of a level-set particle, every sphere inside the
// solid, and the options of the greedy placement that builds it (clumps/sphere_clump.h). SI units.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace lsgrain {

struct ClumpSphere {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
    double radius = 0.0;                               ///< m
};

/// Stopping rules: placement stops at the first one met (an error rule <= 0 is off), or when no
/// candidate adds volume. Errors are relative (0.02 = 2 %) except surfaceError (m).
struct ClumpOptions {
    int maxSpheres = 1000;       ///< at most this many spheres (>= 1)
    double volumeError = 0.0;    ///< |V_clump / V_grain - 1| <= this (0 < e < 1)
    double inertiaError = 0.0;   ///< max_i |I_i,clump / I_i,grain - 1| over the principal moments (0 < e < 1)
    double surfaceError = 0.0;   ///< m: largest distance from the grain's surface to the clump's
    double minRadiusVoxels = 1.0;///< smallest sphere, voxels
    double epsilonVoxels = 1.5;  ///< smoothed-Heaviside half-width of the volume sums (Appendix A.1)
};

/// Throws lsgrain::Error naming the option ("--volume-error 1.5: must lie in (0, 1)").
void validate(const ClumpOptions& options);

struct Clump {
    std::vector<ClumpSphere> spheres;  ///< in the grid's (world) frame, in placement order
    std::string stopRule;              ///< "max-spheres", "volume-error", "inertia-error", "surface-error", "no-gain"
};

}  // namespace lsgrain
