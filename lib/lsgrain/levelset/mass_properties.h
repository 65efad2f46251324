// MassProperties: mass, centroid and inertia of a uniform-density body, and the value type the
// level-set integration (massProperties in levelset/grid_mass.h) returns. SI units.
#pragma once
#include <Eigen/Core>

namespace lsgrain {

struct MassProperties {
    double density = 0.0;                                 ///< kg/m^3
    double volume = 0.0;                                  ///< m^3
    double mass = 0.0;                                    ///< kg
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   ///< m, world frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    ///< kg m^2, about the centroid, world axes
    Eigen::Vector3d principalMoments = Eigen::Vector3d::Zero();  ///< kg m^2, ascending I1 <= I2 <= I3
    Eigen::Matrix3d principalAxes = Eigen::Matrix3d::Identity(); ///< columns: unit axes of I1, I2, I3 (right-handed)
};

/// Fill principalMoments/principalAxes from `inertia` (Eigen's self-adjoint solver).
void diagonalise(MassProperties& mp);

}  // namespace lsgrain
