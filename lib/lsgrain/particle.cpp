#include "lsgrain/particle.h"

#include "lsgrain/levelset/from_mesh.h"
#include "lsgrain/version.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace lsgrain {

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
