// lsgrain study triaxial CONFIG --out DIR [--resume] | --estimate: the paper's study (study/triaxial_study.h):
// abrasion levels -> a triaxial test per level -> levels.csv; figures from scripts/plot_study_triaxial.py.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/error.h"
#include "lsgrain/study/study_estimate.h"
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
        bool resume = false, estimate = false;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("config", args->config, "TOML: the triaxial sections plus [study] (docs/examples/study_*.toml)")->required();
    cmd->add_option("--out,-o", args->out, "study folder (abrasion/, A00.0/ ... per level (A00.0/seed_S/ with study.seeds), levels.csv/json, study.json)");
    cmd->add_flag("--resume", args->resume, "continue a stopped study (finished levels kept, the running one resumes)");
    cmd->add_flag("--estimate", args->estimate, "print the shear steps and wall time per level and seed (study/study_estimate.h) and stop: nothing written");
    cmd->callback([args] {
        const TriaxialStudyConfig config = readTriaxialStudyConfig(args->config);
        if (args->estimate) {
            const StudyEstimate e = estimateStudy(config, availableMemoryBytes());
            std::printf("%s: %s (fresh set)\n", args->config.c_str(), describe(e.fresh).c_str());
            std::printf("level_pct,seed,dt_s,shear_steps,shear_wall_s\n");
            for (const auto& r : e.runs) std::printf("%g,%u,%.4g,%.4g,%.4g\n", r.levelPct, r.seed, r.dt, r.shearSteps, r.shearSeconds);
            std::printf("# total: %.4g shear steps, ~%.1f h of shear on %d threads (compression not included)\n", e.shearSteps, e.shearSeconds / 3600,
                        e.fresh.threads);
            return;
        }
        if (args->out.empty()) throw Error("study triaxial: --out DIR is required (or --estimate)");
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
