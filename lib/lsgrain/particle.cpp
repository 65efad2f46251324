#include "lsgrain/particle.h"

#include "lsgrain/levelset/from_mesh.h"
#include "lsgrain/version.h"

#include <cmath>
#include <filesystem>
#include <sstream>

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

void validateVoxelSize(double h, const std::string& context)
{
    const std::string where = context.empty() ? std::string() : context + ": ";
    if (!std::isfinite(h) || !(h > 0.0)) throw Error(where + "voxel size " + num(h) + " m is not a positive number");
    if (h < kMinVoxelSize)
        throw Error(where + "voxel size " + num(h) + " m is below the smallest OpenVDB supports (" + num(kMinVoxelSize) +
                    " m): lower the resolution or check the units");
    if (h > kMaxVoxelSize)
        throw Error(where + "voxel size " + num(h) + " m is above the largest for a particle (" + num(kMaxVoxelSize) +
                    " m): check the units");
}

openvdb::FloatGrid::Ptr makeParticle(const LoadedMesh& lm, const ParticleOptions& options, const std::string& name)
{
    validate(options);
    openvdb::initialize();
    const double deq = equivalentDiameter(lm.report.volume);
    const double h = options.voxelSize > 0.0 ? options.voxelSize : deq / options.resolution;
    validateVoxelSize(h, lm.source + " (D_eq " + num(deq) + " m at " + num(deq / h) + " voxels per D_eq)");
    auto grid = levelSetFromMesh(lm.mesh, h, options.halfWidthVoxels);
    grid->setName(name.empty() ? std::filesystem::path(lm.source).stem().string() : name);
    grid->insertMeta("lsgrain_source", openvdb::StringMetadata(lm.source));
    grid->insertMeta("lsgrain_units", openvdb::StringMetadata(toString(lm.units)));
    grid->insertMeta("lsgrain_deq_m", openvdb::DoubleMetadata(deq));
    grid->insertMeta("lsgrain_resolution", openvdb::Int32Metadata(int(std::lround(deq / h))));
    grid->insertMeta("lsgrain_half_width_voxels", openvdb::DoubleMetadata(options.halfWidthVoxels));
    grid->insertMeta("lsgrain_version", openvdb::StringMetadata(LSGRAIN_VERSION));
    return grid;
}

}  // namespace lsgrain
