// Test support for the LS-DEM tests: analytic level sets and shapes built from them.
#pragma once
#include "lsgrain/dem/shape.h"

#include <Eigen/Core>
#include <memory>
#include <openvdb/openvdb.h>

namespace test {

/// Sphere of radius R (m) at the origin, voxel R/25 (D/50), band 3 voxels.
openvdb::FloatGrid::Ptr sphereGrid(double R, double voxels = 25);
/// Ellipsoid with semi-axes `axes` along the columns of Q, centred at ctr, voxel dx; values are
/// the first-order distance (F - 1)/|grad F| (exact on the surface, within 0.1 voxel in the band).
openvdb::FloatGrid::Ptr ellipsoidGrid(const Eigen::Vector3d& axes, const Eigen::Matrix3d& Q, const Eigen::Vector3d& ctr, double dx);
/// Box [-a,a]x[-b,b]x[-c,c] (exact distance), voxel dx.
openvdb::FloatGrid::Ptr boxGrid(double a, double b, double c, double dx);
/// Shape (2700 kg/m^3) of a grid with `nodes` nodes.
std::shared_ptr<const lsgrain::Shape> shapeOf(const openvdb::FloatGrid& g, int nodes, unsigned seed = 1);

}  // namespace test
