// lsgrain bench shape FILES...: time the shape pipeline per particle on one core, against a
// dense baseline (Appendix A.2 summed over every voxel of the bounding box, as a dense script
// would) run in the same invocation.
#include "commands.h"
#include "options.h"

#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/heaviside.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <tbb/global_control.h>

namespace lsgrain::cli {
namespace {

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Baseline: dense A.2-A.4 (volume, first and second moments) over every voxel of the active
/// bounding box, one accessor lookup per voxel, as a dense script does. Returns the volume.
double denseVolume(const openvdb::FloatGrid& grid, double eps)
{
    const auto bbox = grid.evalActiveVoxelBoundingBox();
    auto acc = grid.getConstAccessor();
    double s0 = 0, s1[3] = {0, 0, 0}, s2[6] = {0, 0, 0, 0, 0, 0};
    for (auto it = bbox.begin(); it; ++it) {
        const double w = heaviside(-double(acc.getValue(*it)), eps);
        if (w == 0.0) continue;
        const double x = (*it)[0], y = (*it)[1], z = (*it)[2];
        s0 += w;
        s1[0] += w * x, s1[1] += w * y, s1[2] += w * z;
        s2[0] += w * x * x, s2[1] += w * y * y, s2[2] += w * z * z;
        s2[3] += w * x * y, s2[4] += w * x * z, s2[5] += w * y * z;
    }
    const double g = grid.voxelSize()[0];
    volatile double keep = s1[0] + s1[1] + s1[2] + s2[0] + s2[1] + s2[2] + s2[3] + s2[4] + s2[5];
    (void)keep;
    return s0 * g * g * g;
}

}  // namespace

void addBenchCommand(CLI::App& app)
{
    auto* bench = app.add_subcommand("bench", "benchmarks (print ratios against baselines run in the same invocation)");
    bench->require_subcommand(1);
    auto* cmd = bench->add_subcommand("shape", "shape pipeline per particle on one core vs a dense mass baseline");
    struct Args {
        std::vector<std::string> inputs;
        ParticleArgs particle;
        int threads = 1;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("inputs", args->inputs, "mesh files")->required();
    cmd->add_option("--bench-threads", args->threads, "threads for the timing (default 1 = one core)")->capture_default_str();
    args->particle.add(*cmd);
    cmd->callback([args] {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, args->threads));
        const ParticleOptions opts = args->particle.particle;
        validate(opts);
        std::printf("%-26s %8s %7s %7s %7s %7s | %9s %9s %7s\n", "file", "tris", "load_s", "lset_s", "meas_s",
                    "total_s", "mass_s", "dense_s", "ratio");
        double sum = 0, worst = 0;
        for (const auto& path : args->inputs) {
            auto t0 = std::chrono::steady_clock::now();
            const LoadedMesh lm = loadMesh(path, args->particle.load());
            const double tLoad = seconds(t0);
            t0 = std::chrono::steady_clock::now();
            auto grid = makeParticle(lm, opts);
            const double tLset = seconds(t0);
            t0 = std::chrono::steady_clock::now();
            const ShapeRecord r = measureLevelSet(*grid, opts.density, opts.epsilonVoxels);
            const double tMeas = seconds(t0);
            t0 = std::chrono::steady_clock::now();
            const double vSparse = massProperties(*grid, opts.density, opts.epsilonVoxels).volume;
            const double tMass = seconds(t0);
            t0 = std::chrono::steady_clock::now();
            const double vDense = denseVolume(*grid, opts.epsilonVoxels * grid->voxelSize()[0]);
            const double tDense = seconds(t0);
            const double total = tLoad + tLset + tMeas;
            sum += total;
            worst = std::max(worst, total);
            std::printf("%-26s %8zu %7.3f %7.3f %7.3f %7.3f | %9.4f %9.4f %6.1fx  (V %.4g vs dense A.2 %.4g m^3)\n",
                        std::filesystem::path(path).filename().c_str(), lm.mesh.triangles.size(), tLoad, tLset, tMeas,
                        total, tMass, tDense, tDense / tMass, r.mass.volume, vDense);
        }
        const double n = double(args->inputs.size());
        std::printf("mean %.3f s per particle, worst %.3f s, on %d thread(s); target 1 s: mean is %.2fx the budget\n",
                    sum / n, worst, args->threads, sum / n);
    });
}

}  // namespace lsgrain::cli
