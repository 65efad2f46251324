// Wall: a rigid plane for LS-DEM (six of them make the paper's box). Bodies touch
// it through node-to-plane contact (dem/contact_geometry.h). Its position and velocity are under
// external control (a caller, or a controller such as a servo, sets `velocity` or moves `point`);
// the simulation moves it by velocity * dt each step and reports the force the bodies exert on it.
// Units: m, m/s, N, Pa.
#pragma once
#include <Eigen/Core>

namespace lsgrain {

struct Wall {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< a point on the plane, m
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     ///< unit, towards the bodies' side
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    ///< m/s
    double friction = 0;                                   ///< Coulomb mu against bodies
    double area = 0;                                       ///< m^2, for stress(); 0 = not set
    Eigen::Vector3d force = Eigen::Vector3d::Zero();       ///< N, exerted on the wall by the bodies (last step)
    int contacts = 0;                                      ///< bodies touching it (last step)
    double stiffness = 0;                                  ///< N/m, summed normal stiffness of its contacts (last step)

    /// Normal stress on the wall (Pa, compression positive); 0 without an area.
    double stress() const { return area > 0 ? -normal.dot(force) / area : 0; }
};

}  // namespace lsgrain
