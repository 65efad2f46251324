// measureMeshFile: the whole pipeline for one file (load and repair the mesh, build its level set,
// measure it with measureLevelSet). measureLoadedMesh: the same from an already loaded mesh.
// No OpenVDB types here, for users who only want numbers.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/shape/shape_record.h"

namespace lsgrain {

ShapeRecord measureMeshFile(const std::string& path, const MeshLoadOptions& load,
                            const ParticleOptions& options, const WarningSink& warnings = {});

ShapeRecord measureLoadedMesh(const LoadedMesh& mesh, const ParticleOptions& options);

}  // namespace lsgrain
