// lsgrain bench shape FILES...: time the shape pipeline per particle on one core, against a
// dense baseline (Appendix A.2 summed over every voxel of the bounding box, as a dense script
// would) run in the same invocation.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"

#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/diagnostics.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/heaviside.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/SignedFloodFill.h>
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

/// The abrasion benchmark's particle (../shared/bench/abrasion): unit cube rounded by r = 0.15,
/// D/dx = 50, 4 voxels of padding, voxel (i,j,k) sampling the SDF at i dx - c (as the baselines do).
openvdb::FloatGrid::Ptr benchCube(double halfWidth)
{
    const double r = 0.15, a = 1 - 2 * r;
    const double V = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3 * M_PI * r * r * r;
    const double dx = std::cbrt(6 * V / M_PI) / 50;
    const int n = int(std::ceil(1.0 / dx)) + 1 + 8;
    const double c = 0.5 * (n - 1) * dx;
    openvdb::initialize();
    auto g = openvdb::FloatGrid::create(float(halfWidth * dx));
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = g->getAccessor();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const double p[3] = {i * dx - c, j * dx - c, k * dx - c};
                double q[3], o = 0, m = -1e9;
                for (int d = 0; d < 3; ++d) {
                    q[d] = std::abs(p[d]) - (0.5 - r);
                    o += std::max(q[d], 0.0) * std::max(q[d], 0.0);
                    m = std::max(m, q[d]);
                }
                const double sd = std::sqrt(o) + std::min(m, 0.0) - r;
                if (std::abs(sd) < halfWidth * dx) acc.setValue(openvdb::Coord(i, j, k), float(sd));
            }
    openvdb::tools::signedFloodFill(g->tree());
    return g;
}

void addAbrasionBench(CLI::App& bench)
{
    auto* ab = bench.add_subcommand("abrade", "FireyFlow on the abrasion benchmark's rounded cube to 30 % (see scripts/bench_abrade.sh)");
    auto out = std::make_shared<std::string>();
    ab->add_option("--out", *out, "write the level grids (loss_25 ... loss_300) to this .vdb");
    auto flow = std::make_shared<FireyOptions>();
    ab->add_option("--redistance-every", flow->redistanceEvery, "at most this many steps between redistancing")->capture_default_str();
    ab->add_option("--redistance-voxels", flow->redistanceVoxels, "redistance once the surface moved this far, voxels")->capture_default_str();
    ab->add_option("--cfl", flow->cfl, "fraction of the stability limit dx^2/(b kappa)")->capture_default_str();
    ab->add_option("--plateau", flow->plateauVoxels, "full speed for |phi| up to this, voxels")->capture_default_str();
    ab->add_option("--cutoff", flow->cutoffVoxels, "no speed from this |phi| on, voxels")->capture_default_str();
    ab->add_flag("--openvdb-tracker", flow->openVdbTracker, "redistance with tools::LevelSetTracker (slower; same algorithm)");
    ab->add_flag("!--no-extend-speed", flow->extendSpeed, "speed from each voxel's own curvature, not the surface's");
    auto shape = std::make_shared<std::string>("cube");
    ab->add_option("--shape", *shape, "cube (the baselines' rounded cube) or sphere (D = 1 m, dx = 0.02 m)")
        ->check(CLI::IsMember({"cube", "sphere"}))->capture_default_str();
    ab->callback([out, flow, shape] {
        if (!out->empty()) {  // before the work, not after its report
            requireExtension(*out, {".vdb"}, "bench abrade writes an OpenVDB file");
            checkOutputFile(*out);
        }
        const auto cube = *shape == "cube" ? benchCube(5.0)
                                           : openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.5f, openvdb::Vec3f(0.0f), 0.02f, 5.0f);
        AbrasionOptions o;
        o.flow = *flow;
        const auto t0 = std::chrono::steady_clock::now();
        const auto levels = abradeToLevels(*cube, o);
        const std::uint64_t updates = levels.back().voxelUpdates;
        const std::int64_t redist = levels.back().redistancings;
        const double wall = seconds(t0);
        // Gauss-Bonnet: a convex body loses volume at 4 pi b, so 30 % takes 0.3 V0 / (4 pi b).
        const double V0 = massProperties(*cube, 1.0).volume;
        const double lossEnd = levels.back().massLossPct / 100.0;
        std::printf("RESULT gauss_bonnet rate_error=%+.3f %%\n",
                    100.0 * (lossEnd * V0 / levels.back().time / (4.0 * M_PI * o.flow.b) - 1.0));
        std::printf("RESULT lsgrain steps=%lld redistancings=%lld wall=%.3fs voxel_updates=%.4g updates_per_s=%.4e threads=%d\n",
                    (long long)levels.back().steps, (long long)redist, wall, double(updates), updates / wall,
                    int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
        openvdb::GridPtrVec grids;
        for (std::size_t k = 1; k < levels.size(); ++k) {
            auto g = levels[k].grid->deepCopy();
            g->setName("loss_" + std::to_string(int(std::lround(levels[k].targetPct * 10))));
            std::printf("  level %4.1f %%: loss %.3f %%, step %lld, t %.6e s\n", levels[k].targetPct,
                        levels[k].massLossPct, (long long)levels[k].steps, levels[k].time);
            grids.push_back(g);
        }
        if (!out->empty()) writeVdb(*out, grids);
    });
    auto* cmp = bench.add_subcommand("compare", "symmetric-difference volume between same-named level sets of two .vdb files");
    auto files = std::make_shared<std::vector<std::string>>();
    cmp->add_option("files", *files, "A.vdb B.vdb")->required()->expected(2);
    cmp->callback([files] {
        const auto a = readLevelSets((*files)[0]), b = readLevelSets((*files)[1]);
        for (const auto& ga : a)
            for (const auto& gb : b)
                if (ga->getName() == gb->getName()) {
                    const double V = massProperties(*ga, 1.0).volume;
                    std::printf("RESULT compare grid=%s symmetric_difference=%.4e of V\n", ga->getName().c_str(),
                                symmetricDifferenceVolume(*ga, *gb) / V);
                }
    });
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
    cmd->add_option("--bench-threads", args->threads, "threads for the timing (default 1 = one core)")
        ->check(CLI::Range(1, 1024))->capture_default_str();
    args->particle.add(*cmd);
    addAbrasionBench(*bench);
    addAsperityBench(*bench);
    addDemBench(*bench);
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
            (void)massProperties(*grid, opts.density, opts.epsilonVoxels);  // timed: the sparse mass sum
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
