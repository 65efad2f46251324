#include "lsgrain/particle_options.h"

#include "lsgrain/error.h"

namespace lsgrain {

void validate(const ParticleOptions& o)
{
    if (o.voxelSize != 0.0) validateVoxelSize(o.voxelSize, "voxel size option");
    if (!(o.resolution >= 8 && o.resolution <= 1000))
        throw Error("resolution " + std::to_string(o.resolution) + " is out of range (8 to 1000 voxels per D_eq)");
    if (!(o.halfWidthVoxels >= 3.0 && o.halfWidthVoxels <= 20.0))
        throw Error("narrow-band half-width " + num(o.halfWidthVoxels) + " is out of range (3 to 20 voxels)");
    if (!(o.density >= 1.0 && o.density <= 30000.0))
        throw Error("density " + num(o.density) + " kg/m^3 is out of range (1 to 30000)");
    if (!(o.epsilonVoxels >= 0.5 && o.epsilonVoxels <= o.halfWidthVoxels - 1.0))
        throw Error("Heaviside eps " + num(o.epsilonVoxels) + " voxels is out of range (0.5 to half-width - 1)");
}

}  // namespace lsgrain
