// lsgrain abrade IN... --out DIR: Firey abrasion to mass-loss levels, one VDB + meshes + table each.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/defaults.h"
#include "lsgrain/abrasion/abrade_files.h"

#include <iostream>

namespace lsgrain::cli {

void addAbradeCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("abrade", "abrade particles by Firey's law (Gaussian-curvature flow) to mass-loss levels");
    struct Args {
        std::vector<std::string> inputs;
        std::string out, meshFormat = "stl", levels = numberList(kDefaultLevelsPct);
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
        AbradeFilesOptions o;
        o.abrasion = args->abrasion;
        o.abrasion.levelsPct = parseNumberList("--levels", args->levels);
        o.particle = args->particle.particle;
        if (voxelOpt->count() > 0) {
            validateVoxelSize(args->voxelSize, "--voxel-size");
            o.particle.voxelSize = args->voxelSize;
        }
        o.load = args->particle.load();
        o.meshFormat = args->meshFormat;
        o.skipBad = args->skipBad;
        ProgressLine progress("abrade", args->inputs.size());
        const Callbacks cb = terminalCallbacks(progress);
        const AbradeFilesResult r = abradeFiles(args->inputs, args->out, o, cb);
        std::cerr << "lsgrain: abraded " << r.written.size() << " particle(s) to " << o.abrasion.levelsPct.size()
                  << " levels; table " << args->out << "/abrasion.csv\n";
    });
}

}  // namespace lsgrain::cli
