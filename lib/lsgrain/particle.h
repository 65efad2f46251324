// makeParticle: level-set particle from a loaded mesh, with lsgrain's grid metadata.
// Voxel size = D_eq / N with D_eq from the mesh's exact volume. The grid is named after the
// source file's stem (or `name`) and carries: lsgrain_source, lsgrain_units (of the source file;
// the grid itself is in metres), lsgrain_deq_m, lsgrain_resolution, lsgrain_half_width_voxels,
// lsgrain_version.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"

#include <openvdb/openvdb.h>
#include <string>

namespace lsgrain {

openvdb::FloatGrid::Ptr makeParticle(const LoadedMesh& mesh, const ParticleOptions& options,
                                     const std::string& name = {});

}  // namespace lsgrain
