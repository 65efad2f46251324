// lsgrain abrade IN... --out DIR: Firey abrasion to mass-loss levels, one VDB + meshes + table each.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/abrasion/write_abrasion.h"
#include "lsgrain/io/staging_folder.h"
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
        std::string out, meshFormat = "stl", levels = "2.5,5,10,20,30";
        double voxelSize = 0.0;
        bool skipBad = false;
        AbrasionOptions abrasion;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("inputs", args->inputs, "mesh files (STL, OBJ, PLY, OFF) or .vdb level sets")->required();
    cmd->add_option("--out,-o", args->out, "output folder")->required();
    cmd->add_option("--levels", args->levels, "mass-loss levels, % (comma-separated, increasing)")->capture_default_str();
    cmd->add_option("--b", args->abrasion.flow.b, "Firey rate constant b, m^3/s (only sets the time scale)")->capture_default_str();
    cmd->add_option("--cfl", args->abrasion.flow.cfl, "time step as a fraction of dx^2/(b kappa) (stability limit 0.5)")->capture_default_str();
    cmd->add_option("--redistance-every", args->abrasion.flow.redistanceEvery, "at most this many steps between redistancings (band rebuilds)")->capture_default_str();
    cmd->add_option("--redistance-voxels", args->abrasion.flow.redistanceVoxels,
                    "redistance once the surface has moved this far somewhere, voxels")->capture_default_str();
    cmd->add_option("--mesh-format", args->meshFormat, "mesh format per level: stl, obj or ply")
        ->check(CLI::IsMember({"stl", "obj", "ply"}))->capture_default_str();
    auto* voxelOpt = cmd->add_option("--voxel-size", args->voxelSize, "voxel size, m, for every particle (instead of --resolution)");
    cmd->add_flag("--skip-bad", args->skipBad, "warn about inputs that fail and write the others");
    args->particle.add(*cmd);
    cmd->callback([args, voxelOpt] {
        ParticleOptions& po = args->particle.particle;
        args->particle.validate();
        args->abrasion.levelsPct = parseNumberList("--levels", args->levels);
        validateLevels(args->abrasion.levelsPct);
        validate(args->abrasion.flow);
        if (voxelOpt->count() > 0) validateVoxelSize(args->voxelSize, "--voxel-size");
        else args->voxelSize = 0.0;
        if (po.resolution < 20 && args->voxelSize <= 0.0)
            throw Error("resolution " + std::to_string(po.resolution) + " is too coarse for abrasion (need at least 20 voxels per D_eq)");
        const auto& in = args->inputs;
        std::map<std::string, std::string> stems;  // outputs are named by stem: they must differ
        std::vector<std::string> outputs{args->out + "/abrasion.csv", args->out + "/abrasion.json"};
        for (const auto& f : in) {
            const std::string stem = std::filesystem::path(f).stem().string();
            auto [it, fresh] = stems.emplace(stem, f);
            if (!fresh) throw Error(f + ": same file stem as " + it->second + " (outputs would collide)");
            for (const std::string tail : {".vdb", "_levels.csv", "_levels.json"}) outputs.push_back(args->out + "/" + stem + tail);
            for (double pct : args->abrasion.levelsPct)
                outputs.push_back(args->out + "/" + stem + "_" + levelName(pct) + "." + args->meshFormat);
            outputs.push_back(args->out + "/" + stem + "_" + levelName(0.0) + "." + args->meshFormat);
        }
        for (const auto& o : outputs) refuseOverwrite(o, in);
        // Every file goes to a staging folder first: all or nothing (docs/cli.md, "Batches").
        StagingFolder stage(args->out);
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
                rows[i] = writeAbrasionOutputs(stage.path(), stem, levels, args->meshFormat, po.density);
            } catch (const Error& e) {
                const std::string msg = e.what();
                errors[i] = msg.rfind(in[i], 0) == 0 ? msg : in[i] + ": " + msg;
            } catch (const std::bad_alloc&) {
                errors[i] = in[i] + ": out of memory while abrading (lower --resolution)";
            }
            progress.step(stem);
        });
        if (interrupted()) throw Error("interrupted: nothing written");
        std::vector<AbrasionRow> all;
        std::size_t done = 0;
        for (std::size_t i = 0; i < in.size(); ++i) {
            if (errors[i].empty()) {
                all.insert(all.end(), rows[i].begin(), rows[i].end());
                ++done;
            } else if (args->skipBad) {
                printWarning("skipped " + errors[i]);
            } else {
                throw Error(errors[i]);
            }
        }
        if (done == 0) throw Error("no input could be abraded");
        writeAbrasionCsv(stage.file("abrasion.csv"), all);
        writeAbrasionJson(stage.file("abrasion.json"), all);
        stage.commit();
        std::cerr << "lsgrain: abraded " << done << " particle(s) to " << args->abrasion.levelsPct.size()
                  << " levels; table " << args->out << "/abrasion.csv\n";
    });
}

}  // namespace lsgrain::cli
