// lsgrain study triaxial CONFIG --out DIR [--resume]: the paper's study (study/triaxial_study.h):
// abrasion levels -> a triaxial test per level -> levels.csv; figures from scripts/plot_study_triaxial.py.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/study/triaxial_study.h"

#include <cstdio>
#include <iostream>

namespace lsgrain::cli {

void addStudyTriaxialCommand(CLI::App& study)
{
    auto* cmd = study.add_subcommand("triaxial", "the paper's study: abrade the shape set, a triaxial test and its analysis per level, one table");
    struct Args {
        std::string config, out;
        bool resume = false;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("config", args->config, "TOML: the triaxial sections plus [study] (docs/examples/study_*.toml)")->required();
    cmd->add_option("--out,-o", args->out, "study folder (abrasion/, A00.0/ ... per level, levels.csv/json, study.json)")->required();
    cmd->add_flag("--resume", args->resume, "continue a stopped study (finished levels kept, the running one resumes)");
    cmd->callback([args] {
        const TriaxialStudyConfig config = readTriaxialStudyConfig(args->config);
        Progress progress("study", config.levelsPct.size());
        Callbacks cb;
        cb.warn = printWarning;
        cb.status = [&](const std::string& s) { progress.show(s); };
        cb.stop = interrupted;
        const auto r = runTriaxialStudy(config, args->out, args->resume, cb, [&](const TriaxialStudyProgress& p) {
            char buf[200], left[48] = "";
            if (p.remainingSeconds >= 0) std::snprintf(left, sizeof left, ", study %.0f min left", p.remainingSeconds / 60);
            std::snprintf(buf, sizeof buf, "level %d/%d A_l %.1f %%: %s, eps1 %.3f%s", p.level + 1, p.levels, p.levelPct, p.stage.c_str(),
                          p.axialStrain, left);
            progress.show(buf);
        });
        std::cerr << "lsgrain: study of " << r.rows.size() << " levels in " << args->out << ": levels.csv, levels.json; figures: "
                  << "/usr/bin/python3 scripts/plot_study_triaxial.py " << args->out << "\n";
    });
}

}  // namespace lsgrain::cli
