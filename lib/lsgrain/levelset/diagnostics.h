// Level-set diagnostics used by tests and benchmarks.
// symmetricDifferenceVolume: volume (m^3) of the region inside exactly one of two level sets on the
// same lattice, sum over voxels of |H(-phi_a) - H(-phi_b)| dx^3 with the Appendix's smoothed
// Heaviside (eps = 1.5 voxels, so sub-voxel shifts count), over the union of both narrow bands: exact while each surface lies inside the
// other's band (surfaces closer than the band half-width everywhere).
// unitGradientFraction: fraction of active voxels whose central-difference |grad phi| lies within
// 1 +- tol, counting only voxels whose stencil stays inside the band (|phi| < background - dx).
#pragma once
#include <openvdb/openvdb.h>

namespace lsgrain {

double symmetricDifferenceVolume(const openvdb::FloatGrid& a, const openvdb::FloatGrid& b);

double unitGradientFraction(const openvdb::FloatGrid& grid, double tol);

}  // namespace lsgrain
