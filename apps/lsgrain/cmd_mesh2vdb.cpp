// lsgrain mesh2vdb IN -o OUT.vdb: narrow-band level set of a mesh, with lsgrain metadata.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/particle.h"

#include <iostream>

namespace lsgrain::cli {

void addMesh2VdbCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("mesh2vdb", "convert a closed mesh to an OpenVDB level set (metres, positive outside)");
    struct Args {
        std::string input, output, name;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("input", args->input, "mesh file (STL, OBJ, PLY, OFF)")->required();
    cmd->add_option("-o,--output", args->output, "output .vdb file")->required();
    cmd->add_option("--name", args->name, "grid name (default: the input's file stem)");
    args->particle.add(*cmd);
    cmd->callback([args] {
        args->particle.validate();
        refuseOverwrite(args->output, {args->input});
        requireExtension(args->output, {".vdb"}, "mesh2vdb writes an OpenVDB file");
        checkOutputFile(args->output);
        const LoadedMesh mesh = loadMesh(args->input, args->particle.load(), printWarning);
        auto grid = makeParticle(mesh, args->particle.particle, args->name);
        throwIfInterrupted();
        writeVdb(args->output, {grid});
        std::cerr << "lsgrain: wrote " << args->output << " (grid '" << grid->getName() << "', voxel "
                  << grid->voxelSize()[0] << " m, " << grid->activeVoxelCount() << " active voxels)\n";
    });
}

}  // namespace lsgrain::cli
