// A clump as each DEM code reads it (text; lengths in m, mass in kg, inertia in kg m^2 unless said).
// `spheres` in the frame the caller chose (toBodyFrame: the clump's centroid at the origin, its
// principal axes along x, y, z); `inertia` the clump's inertia tensor about its centroid in that
// frame, `volume` (m^3) and `density` (kg/m^3) those of the union (clumps/clump_fidelity.h).
//   clumpSpheresCsv     x_m,y_m,z_m,r_m per sphere (EDEM's and PFC's table imports)
//   liggghtsSpheres     LIGGGHTS's multisphere template file: "x y z r" per line
//   liggghtsTemplate    the `fix particletemplate/multisphere` line reading that file (mass and inertia given)
//   yadeClump           a Python file: SPHERES, add_clump(); run alone (yade -n -x) it adds one clump
//                       (mass and inertia of the union set on the clump) and runs a few steps
//   pfcClumpTemplate    PFC's `clump template create ... pebbles` command (inertia per unit density, m^5)
#pragma once
#include "lsgrain/clumps/clump.h"

#include <Eigen/Core>
#include <string>

namespace lsgrain {

struct ClumpBody {
    std::string name;
    std::vector<ClumpSphere> spheres;
    double volume = 0, density = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2, about the centroid, the spheres' frame
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); ///< m, the spheres' frame (0 in the body frame)
};

std::string clumpSpheresCsv(const ClumpBody& body);
std::string liggghtsSpheres(const ClumpBody& body);
std::string liggghtsTemplate(const ClumpBody& body, const std::string& sphereFile);
std::string yadeClump(const ClumpBody& body);
std::string pfcClumpTemplate(const ClumpBody& body);

}  // namespace lsgrain
