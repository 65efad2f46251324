// widenBand: a level set's narrow band rebuilt wider, for grids other tools wrote (OpenVDB's
// default half-width is 3 voxels: tools::createLevelSetSphere, Houdini, Blender) where the
// abrasion flow needs 5 (its speed cutoff, FireyOptions::cutoffVoxels).
// Input: a level set (uniform voxels, positive outside) whose band is thinner than halfWidthVoxels.
// Output: a new grid, band half-width = halfWidthVoxels (background = halfWidthVoxels x voxel):
// every value of the old band is kept bit for bit, the new voxels are the Eikonal solution
// |grad phi| = 1 marched out from it (tools::dilateSdf, fast sweeping, first order), voxels at or
// beyond the new half-width are inactive (+-background), as levelSetFromMesh leaves them. Name,
// transform, class and metadata are kept (lsgrain_half_width_voxels updated where present).
// Units: the grid's (m). Deterministic (fast sweeping's order is fixed).
#pragma once
#include <openvdb/openvdb.h>

namespace lsgrain {

/// background / voxel size.
double bandHalfWidthVoxels(const openvdb::FloatGrid& grid);

/// Throws lsgrain::Error when halfWidthVoxels is not in (current half-width, 20].
openvdb::FloatGrid::Ptr widenBand(const openvdb::FloatGrid& grid, double halfWidthVoxels);

}  // namespace lsgrain
