// lsgrain analyze RUN_DIR [--out DIR] [--no-vtk] [--critical-strain E]: the micromechanics of a
// triaxial run (lib/lsgrain/micro/analyze_run.h) from its contact snapshots.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/micro/analyze_run.h"

#include <cstdio>
#include <string>

namespace lsgrain::cli {

void addAnalyzeCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("analyze", "micromechanics of a triaxial run: subnetworks, friction mobilization, fabric (docs/micro.md)");
    auto run = std::make_shared<std::string>();
    auto o = std::make_shared<AnalyzeOptions>();
    cmd->add_option("run", *run, "triaxial run folder (with contacts/contacts_STEP.bin)")->required();
    cmd->add_option("--out,-o", o->out, "output folder (default RUN/analysis; replaced as a whole)");
    cmd->add_flag("--no-vtk", [o](std::int64_t) { o->vtk = false; }, "skip the force-chain .vtp files");
    cmd->add_option("--critical-strain", o->critStrain, "critical state: mean over snapshots with eps1 >= this (-)")->check(CLI::Range(0.0, 0.99));
    cmd->callback([run, o] {
        ProgressLine progress("analyze", 0);
        const AnalyzeResult r = analyzeRun(*run, *o, terminalCallbacks(progress));
        std::printf("analyze: %d snapshots (%d in the critical state) -> %s/micro_snapshots.csv, normals.csv, summary.json%s\n", r.snapshots,
                    r.critical, r.out.c_str(), o->vtk ? ", force_chains.pvd" : "");
    });
}

}  // namespace lsgrain::cli
