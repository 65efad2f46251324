// lsgrain study shapes DIR_OR_FILES... --out OUT: abrade every particle, measure every level
// (shape indices, APSS asperity radii), write the study tables and per-level PLY meshes
// (study/study_files.h); the figures and report come from scripts/plot_study.py.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/defaults.h"
#include "lsgrain/study/study_files.h"

#include <iostream>

namespace lsgrain::cli {

void addStudyCommand(CLI::App& app)
{
    auto* study = app.add_subcommand("study", "studies over many particles");
    study->require_subcommand(1);
    addStudyTriaxialCommand(*study);
    auto* cmd = study->add_subcommand("shapes", "shape evolution under abrasion: indices and asperity radii per level, tables for the figures");
    struct Args {
        std::vector<std::string> inputs;
        std::string out, grading, levels = numberList(kDefaultLevelsPct);
        StudyOptions study;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("inputs", args->inputs, "mesh files or folders of meshes")->required();
    cmd->add_option("-o,--out", args->out, "output folder")->required();
    cmd->add_option("--levels", args->levels, "mass-loss levels, % (comma-separated, increasing)")->capture_default_str();
    cmd->add_option("--grading", args->grading, "grading limits CSV (sieve_mm,lower_pct,upper_pct) for the size-distribution figure");
    cmd->add_option("--filter-scale", args->study.apss.filterScale, "APSS neighbourhood, in units of each vertex's radius")->capture_default_str();
    args->particle.add(*cmd);
    cmd->callback([args] {
        args->particle.validate();
        StudyFilesOptions o;
        o.study = args->study;
        o.study.abrasion.levelsPct = parseNumberList("--levels", args->levels);
        o.particle = args->particle.particle;
        o.load = args->particle.load();
        o.gradingFile = args->grading;
        validateLevels(o.study.abrasion.levelsPct);  // option errors before a folder's (studyFiles checks again)
        validate(o.study.apss);
        const auto in = expandMeshInputs(args->inputs);
        ProgressLine progress("study", in.size());
        const Callbacks cb = terminalCallbacks(progress);
        const StudyFilesResult r = studyFiles(args->inputs, args->out, o, cb);
        const auto& levels = o.study.abrasion.levelsPct;
        std::cerr << "lsgrain: studied " << r.inputs.size() << " particle(s) at " << levels.size() + 1
                  << " levels; tables in " << args->out << " (study.csv, ra_histograms.csv, psd.csv), meshes in "
                  << args->out << "/meshes; figures: /usr/bin/python3 scripts/plot_study.py " << args->out << "\n";
    });
}

}  // namespace lsgrain::cli
