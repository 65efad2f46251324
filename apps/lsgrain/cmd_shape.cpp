// lsgrain shape IN... [--csv FILE] [--json FILE]: mass properties and shape indices per particle.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/io/shape_table.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/shape/measure_files.h"

#include <iostream>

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
        if (!args->csv.empty()) requireExtension(args->csv, {".csv"}, "--csv writes CSV");
        if (!args->json.empty()) requireExtension(args->json, {".json"}, "--json writes JSON");
        for (const std::string* out : {&args->csv, &args->json})
            if (!out->empty()) {
                refuseOverwrite(*out, in);
                checkOutputFile(*out);
            }
        if (!args->csv.empty() && !args->json.empty() && args->csv == args->json)
            throw Error(args->csv + ": given as both --csv and --json");
        MeasureFilesOptions o;
        o.particle = opts, o.load = load, o.skipBad = args->skipBad;
        ProgressLine progress("shape", in.size());
        const Callbacks cb = terminalCallbacks(progress);
        const std::vector<ShapeRecord> good = measureFiles(in, o, cb).rows;
        if (!args->csv.empty()) writeShapeCsv(args->csv, good);
        if (!args->json.empty()) writeShapeJson(args->json, good);
        if (args->csv.empty() && args->json.empty()) std::cout << shapeCsv(good);
    });
}

}  // namespace lsgrain::cli
