// lsgrain shape IN... [--csv FILE] [--json FILE]: mass properties and shape indices per particle.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/io/shape_table.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/shape/measure.h"

#include <filesystem>
#include <iostream>
#include <tbb/parallel_for.h>

namespace lsgrain::cli {

void addShapeCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("shape", "measure particles: volume, mass, inertia, D_eq, F, E, Zingg, alpha_p, area, sphericity");
    struct Args {
        std::vector<std::string> inputs;
        std::string csv, json;
        bool skipBad = false;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("inputs", args->inputs, "mesh files (STL, OBJ, PLY, OFF)")->required();
    cmd->add_option("--csv", args->csv, "write the table as CSV (units in the header)");
    cmd->add_option("--json", args->json, "write the table as JSON (units in the keys)");
    cmd->add_flag("--skip-bad", args->skipBad, "warn about unreadable or invalid inputs and go on");
    args->particle.add(*cmd);
    cmd->callback([args] {
        const ParticleOptions opts = args->particle.particle;
        args->particle.validate();
        const MeshLoadOptions load = args->particle.load();
        const auto& in = args->inputs;
        // Outputs are checked before any work, so a bad --json does not leave a --csv behind.
        for (const std::string* out : {&args->csv, &args->json})
            if (!out->empty()) {
                refuseOverwrite(*out, in);
                checkOutputFile(*out);
            }
        if (!args->csv.empty() && !args->json.empty() && args->csv == args->json)
            throw Error(args->csv + ": given as both --csv and --json");
        std::vector<ShapeRecord> rows(in.size());
        std::vector<std::string> errors(in.size());
        Progress progress("shape", in.size());
        tbb::parallel_for(std::size_t(0), in.size(), [&](std::size_t i) {
            if (interrupted()) return;
            try {
                rows[i] = measureMeshFile(in[i], load, opts, printWarning);
            } catch (const Error& e) {
                errors[i] = e.what();
            } catch (const std::bad_alloc&) {
                errors[i] = in[i] + ": out of memory while measuring (lower --resolution)";
            }
            progress.step(std::filesystem::path(in[i]).filename().string());
        });
        throwIfInterrupted();
        std::vector<ShapeRecord> good;
        for (std::size_t i = 0; i < in.size(); ++i) {
            if (errors[i].empty()) good.push_back(rows[i]);
            else if (args->skipBad) printWarning("skipped " + errors[i]);
            else throw Error(errors[i]);
        }
        if (good.empty()) throw Error("no input could be measured");
        if (!args->csv.empty()) writeShapeCsv(args->csv, good);
        if (!args->json.empty()) writeShapeJson(args->json, good);
        if (args->csv.empty() && args->json.empty()) std::cout << shapeCsv(good);
    });
}

}  // namespace lsgrain::cli
