// levelSetFromMesh: narrow-band signed distance field of a closed mesh (Eq. 2).
// Input: closed, outward-wound Mesh (m); voxel size (m); band half-width (voxels, each side).
// Output: openvdb::FloatGrid, class level set, positive outside, background = halfWidth * voxel,
// interior beyond the band as inactive negative tiles/voxels. Several shells: each is built as a
// solid; outward ones are united, inward-wound ones (voids, see cleanMesh) subtracted (CSG).
// The transform is a plain scale (index (0,0,0) at the world origin).
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

openvdb::FloatGrid::Ptr levelSetFromMesh(const Mesh& mesh, double voxelSize, double halfWidthVoxels);

}  // namespace lsgrain
