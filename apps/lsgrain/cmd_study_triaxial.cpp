// lsgrain study triaxial CONFIG --out DIR [--resume]: the paper's study (study/triaxial_study.h):
// abrasion levels -> a triaxial test per level -> levels.csv; figures from scripts/plot_study_triaxial.py.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/study/triaxial_study.h"

#include <algorithm>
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
    cmd->add_option("--out,-o", args->out, "study folder (abrasion/, A00.0/ ... per level (A00.0/seed_S/ with study.seeds), levels.csv/json, study.json)")->required();
    cmd->add_flag("--resume", args->resume, "continue a stopped study (finished levels kept, the running one resumes)");
    cmd->callback([args] {
        const TriaxialStudyConfig config = readTriaxialStudyConfig(args->config);
        ProgressLine progress("study", config.levelsPct.size() * std::max<std::size_t>(1, config.seeds.size()));
        TriaxialStudyResult r;
        try {
            r = runTriaxialStudy(config, args->out, args->resume, terminalCallbacks(progress));
        } catch (const Interrupted& e) {
            throw Interrupted(std::string(e.what()) + " (--resume)");
        }
        std::cerr << "lsgrain: study of " << r.rows.size() << " levels" << (config.seeds.empty() ? "" : " x " + std::to_string(config.seeds.size()) + " seeds")
                  << " in " << args->out << ": levels.csv, levels.json" << (config.seeds.empty() ? "" : ", runs.csv, runs.json") << "; figures: "
                  << "/usr/bin/python3 scripts/plot_study_triaxial.py " << args->out << "\n";
    });
}

}  // namespace lsgrain::cli
