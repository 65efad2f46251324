// measureLevelSet: mass properties (Appendix A.2-A.4) and shape indices (section 2.1) of a
// level-set particle; area and alpha_p come from its zero iso-surface (levelSetToMesh), the
// normals in alpha_p from the gradient of phi (smooth; triangle normals of the iso-surface are
// faceted and add ~0.8 degrees on a sphere at N = 50).
// Input: level-set grid (m), density (kg/m^3), Heaviside eps (voxels). The record's name is the
// grid's name, resolution and source from lsgrain metadata when present.
#pragma once
#include "lsgrain/mesh/mesh.h"
#include "lsgrain/shape/shape_record.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

/// Outward unit normal at each triangle centre of `surface` from the gradient of phi.
std::vector<Eigen::Vector3d> levelSetNormals(const openvdb::FloatGrid& grid, const Mesh& surface);

ShapeRecord measureLevelSet(const openvdb::FloatGrid& grid, double density, double epsilonVoxels = 1.5);

}  // namespace lsgrain
