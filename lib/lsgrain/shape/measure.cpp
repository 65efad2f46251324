#include "lsgrain/shape/measure.h"

#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

namespace lsgrain {

ShapeRecord measureLoadedMesh(const LoadedMesh& mesh, const ParticleOptions& options)
{
    return measureLevelSet(*makeParticle(mesh, options), options.density, options.epsilonVoxels);
}

ShapeRecord measureMeshFile(const std::string& path, const MeshLoadOptions& load,
                            const ParticleOptions& options, const WarningSink& warnings)
{
    validate(options);
    return measureLoadedMesh(loadMesh(path, load, warnings), options);
}

}  // namespace lsgrain
