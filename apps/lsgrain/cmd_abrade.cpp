// lsgrain abrade IN... --out DIR: Firey abrasion to mass-loss levels, one VDB + meshes + table each.
#include "commands.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/abrasion/write_abrasion.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/particle.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <tbb/parallel_for.h>

namespace lsgrain::cli {
namespace {

openvdb::FloatGrid::Ptr loadParticle(const std::string& path, const ParticleArgs& pa, double voxelSize)
{
    if (std::filesystem::path(path).extension() == ".vdb") return readLevelSets(path).front();
    const LoadedMesh mesh = loadMesh(path, pa.load(), printWarning);
    ParticleOptions o = pa.particle;
    const double deq = equivalentDiameter(mesh.report.volume);
    if (voxelSize > 0.0) {
        const double n = deq / voxelSize;
        if (n < 20.0)
            throw Error(path + ": particle too small for the voxel size (D_eq/voxel = " + num(n) +
                        ", abrasion needs at least 20)");
        o.resolution = int(std::lround(n));
    }
    return makeParticle(mesh, o);
}

}  // namespace

void addAbradeCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("abrade", "abrade particles by Firey's law (Gaussian-curvature flow) to mass-loss levels");
    struct Args {
        std::vector<std::string> inputs;
        std::string out, meshFormat = "stl";
        double voxelSize = 0.0;
        AbrasionOptions abrasion;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("inputs", args->inputs, "mesh files (STL, OBJ, PLY, OFF) or .vdb level sets")->required();
    cmd->add_option("--out,-o", args->out, "output folder")->required();
    cmd->add_option("--levels", args->abrasion.levelsPct, "mass-loss levels, % (comma-separated, increasing)")
        ->delimiter(',')->capture_default_str();
    cmd->add_option("--b", args->abrasion.flow.b, "Firey rate constant b, m^3/s (only sets the time scale)")->capture_default_str();
    cmd->add_option("--cfl", args->abrasion.flow.cfl, "time step as a fraction of dx^2/(b kappa) (stability limit 0.5)")->capture_default_str();
    cmd->add_option("--redistance-every", args->abrasion.flow.redistanceEvery, "at most this many steps between redistancings (band rebuilds)")->capture_default_str();
    cmd->add_option("--redistance-voxels", args->abrasion.flow.redistanceVoxels,
                    "redistance once the surface has moved this far somewhere, voxels")->capture_default_str();
    cmd->add_option("--mesh-format", args->meshFormat, "mesh format per level: stl, obj or ply")
        ->check(CLI::IsMember({"stl", "obj", "ply"}))->capture_default_str();
    cmd->add_option("--voxel-size", args->voxelSize, "voxel size, m, for every particle (instead of --resolution)");
    args->particle.add(*cmd);
    cmd->callback([args] {
        ParticleOptions& po = args->particle.particle;
        validate(po);
        validateLevels(args->abrasion.levelsPct);
        validate(args->abrasion.flow);
        if (po.resolution < 20 && args->voxelSize <= 0.0)
            throw Error("resolution " + std::to_string(po.resolution) + " is too coarse for abrasion (need at least 20 voxels per D_eq)");
        if (!(args->voxelSize >= 0.0)) throw Error("--voxel-size must be positive");
        const auto& in = args->inputs;
        std::map<std::string, std::string> stems;  // outputs are named by stem: they must differ
        for (const auto& f : in) {
            auto [it, fresh] = stems.emplace(std::filesystem::path(f).stem().string(), f);
            if (!fresh) throw Error(f + ": same file stem as " + it->second + " (outputs would collide)");
        }
        std::vector<std::vector<AbrasionRow>> rows(in.size());
        std::vector<std::string> errors(in.size());
        Progress progress("abrade", in.size());
        std::mutex statusMutex;
        tbb::parallel_for(std::size_t(0), in.size(), [&](std::size_t i) {
            const std::string stem = std::filesystem::path(in[i]).stem().string();
            try {
                throwIfInterrupted();
                const auto grid = loadParticle(in[i], args->particle, args->voxelSize);
                const double last = args->abrasion.levelsPct.back();
                const auto levels = abradeToLevels(*grid, args->abrasion, [&](const FireyFlow& f) {
                    char buf[160];
                    std::snprintf(buf, sizeof buf, "%s: %.2f %% of %.1f %% mass loss, step %lld", stem.c_str(),
                                  100.0 * f.massLoss(), last, (long long)f.steps());
                    progress.show(buf);
                    return !interrupted();
                });
                throwIfInterrupted();
                rows[i] = writeAbrasionOutputs(args->out, stem, levels, args->meshFormat, po.density);
            } catch (const Error& e) {
                const std::string msg = e.what();
                errors[i] = msg.rfind(in[i], 0) == 0 ? msg : in[i] + ": " + msg;
            }
            progress.step(stem);
        });
        if (interrupted()) throw Error("interrupted: finished particles are complete, the others wrote nothing");
        std::vector<AbrasionRow> all;
        for (std::size_t i = 0; i < in.size(); ++i) {
            if (!errors[i].empty()) throw Error(errors[i]);
            all.insert(all.end(), rows[i].begin(), rows[i].end());
        }
        writeAbrasionCsv((std::filesystem::path(args->out) / "abrasion.csv").string(), all);
        writeAbrasionJson((std::filesystem::path(args->out) / "abrasion.json").string(), all);
        std::cerr << "lsgrain: abraded " << in.size() << " particle(s) to " << args->abrasion.levelsPct.size()
                  << " levels; table " << args->out << "/abrasion.csv\n";
    });
}

}  // namespace lsgrain::cli
