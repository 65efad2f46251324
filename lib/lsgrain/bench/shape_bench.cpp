#include "lsgrain/bench/shape_bench.h"
#include "lsgrain/bench/dense_mass.h"
#include "lsgrain/bench/stopwatch.h"

#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

namespace lsgrain {

ShapeBench benchShapeFile(const std::string& path, const MeshLoadOptions& load, const ParticleOptions& opts)
{
    ShapeBench b;
    Stopwatch clock;
    const LoadedMesh lm = loadMesh(path, load);
    b.load = clock.seconds();
    b.triangles = lm.mesh.triangles.size();
    clock.restart();
    auto grid = makeParticle(lm, opts);
    b.levelSet = clock.seconds();
    clock.restart();
    const ShapeRecord r = measureLevelSet(*grid, opts.density, opts.epsilonVoxels);
    b.measure = clock.seconds();
    b.volume = r.mass.volume;
    clock.restart();
    (void)massProperties(*grid, opts.density, opts.epsilonVoxels);  // timed: the sparse mass sum
    b.sparseMass = clock.seconds();
    clock.restart();
    b.denseVolume = denseVolume(*grid, opts.epsilonVoxels * grid->voxelSize()[0]);
    b.denseMass = clock.seconds();
    return b;
}

}  // namespace lsgrain
