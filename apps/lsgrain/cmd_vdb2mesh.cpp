// lsgrain vdb2mesh IN.vdb -o OUT.{stl,obj,ply}: zero iso-surface of a level-set grid.
#include "commands.h"
#include "arg_checks.h"
#include "terminal.h"

#include "lsgrain/error.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/mesh/save_mesh.h"

#include <filesystem>
#include <iostream>

namespace lsgrain::cli {

void addVdb2MeshCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("vdb2mesh", "mesh an iso-surface of a level-set grid (tools::volumeToMesh)");
    struct Args {
        std::string input, output, grid;
        double iso = 0.0;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("input", args->input, "input .vdb file")->required();
    cmd->add_option("-o,--output", args->output, "output mesh: .stl (binary), .obj or .ply (binary)")->required();
    cmd->add_option("--grid", args->grid, "grid name (default: the first float level set)");
    cmd->add_option("--iso", args->iso, "iso-value, m (0 = the surface; must lie inside the narrow band)")
        ->capture_default_str();
    cmd->callback([args] {
        refuseOverwrite(args->output, {args->input});
        requireExtension(args->output, {".stl", ".obj", ".ply"}, "unknown mesh format");
        checkOutputFile(args->output);
        const auto grids = readLevelSets(args->input, printWarning);
        const openvdb::FloatGrid::Ptr grid = levelSetNamed(grids, args->grid, args->input);
        if (args->grid.empty() && grids.size() > 1) {
            std::string names;
            for (const auto& g : grids) names += (names.empty() ? "" : ", ") + g->getName();
            printWarning(args->input + " holds " + std::to_string(grids.size()) + " level sets (" + names + "); meshing '" +
                         grid->getName() + "' (choose one with --grid)");
        }
        Mesh mesh;
        try {
            mesh = levelSetToMesh(*grid, args->iso);
        } catch (const Error& e) {
            throw Error(args->input + ": --iso: " + e.what());
        }
        if (mesh.empty()) throw Error(args->input + ": grid '" + grid->getName() + "' has an empty surface");
        throwIfInterrupted();
        saveMesh(mesh, args->output, "lsgrain " + grid->getName() + " of " + std::filesystem::path(args->input).filename().string() + ", metres");
        std::cerr << "lsgrain: wrote " << args->output << " (grid '" << grid->getName() << "', " << mesh.triangles.size()
                  << " triangles)\n";
    });
}

}  // namespace lsgrain::cli
