// The shape benchmark: the pipeline's parts timed on one file (load, level set, measures), and
// the sparse mass sum against the dense baseline (bench/dense_mass.h) on the same grid. Units: s, m^3.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"

#include <cstddef>
#include <string>

namespace lsgrain {

struct ShapeBench {
    std::size_t triangles = 0;                       ///< of the loaded mesh
    double load = 0, levelSet = 0, measure = 0;      ///< s: loadMesh, makeParticle, measureLevelSet
    double sparseMass = 0, denseMass = 0;            ///< s: massProperties, denseVolume
    double volume = 0, denseVolume = 0;              ///< m^3: measureLevelSet's, the dense sums'
    double total() const { return load + levelSet + measure; }
};

/// Runs and times each part once on `path` (threads as the caller's TBB limit).
ShapeBench benchShapeFile(const std::string& path, const MeshLoadOptions& load, const ParticleOptions& particle);

}  // namespace lsgrain
