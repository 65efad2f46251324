// lsgrain study shapes DIR_OR_FILES... --out OUT: abrade every particle, measure every level
// (shape indices, APSS asperity radii), write the study tables and per-level PLY meshes
// (study/study_outputs.h); the figures and report come from scripts/plot_study.py.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/particle.h"
#include "lsgrain/study/grading.h"
#include "lsgrain/study/study_outputs.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <tbb/parallel_for.h>

namespace fs = std::filesystem;

namespace lsgrain::cli {
namespace {

/// Files as given; folders expand to their meshes (.stl .obj .ply .off), sorted.
std::vector<std::string> expandInputs(const std::vector<std::string>& in)
{
    std::vector<std::string> out;
    for (const auto& p : in) {
        if (!fs::is_directory(p)) {
            out.push_back(p);
            continue;
        }
        std::vector<std::string> found;
        for (const auto& e : fs::directory_iterator(p)) {
            std::string ext = e.path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
            if (e.is_regular_file() && (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off"))
                found.push_back(e.path().string());
        }
        if (found.empty()) throw Error(p + ": folder holds no mesh (.stl .obj .ply .off)");
        std::sort(found.begin(), found.end());
        out.insert(out.end(), found.begin(), found.end());
    }
    return out;
}

}  // namespace

void addStudyCommand(CLI::App& app)
{
    auto* study = app.add_subcommand("study", "studies over many particles");
    study->require_subcommand(1);
    addStudyTriaxialCommand(*study);
    auto* cmd = study->add_subcommand("shapes", "shape evolution under abrasion: indices and asperity radii per level, tables for the figures");
    struct Args {
        std::vector<std::string> inputs;
        std::string out, grading, levels = "2.5,5,10,20,30";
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
        ParticleOptions& po = args->particle.particle;
        args->particle.validate();
        args->study.abrasion.levelsPct = parseNumberList("--levels", args->levels);
        validateLevels(args->study.abrasion.levelsPct);
        validate(args->study.apss);
        args->study.density = po.density;
        checkOutputFolder(args->out);  // before the work, not after
        const std::vector<GradingLimit> grading = args->grading.empty() ? std::vector<GradingLimit>{} : readGrading(args->grading);
        const auto in = expandInputs(args->inputs);
        std::map<std::string, std::string> stems;
        for (const auto& f : in) {
            auto [it, fresh] = stems.emplace(fs::path(f).stem().string(), f);
            if (!fresh) throw Error(f + ": same file stem as " + it->second + " (outputs would collide)");
        }
        std::vector<ParticleStudy> studies(in.size());
        std::vector<std::string> errors(in.size());
        Progress progress("study", in.size());
        tbb::parallel_for(std::size_t(0), in.size(), [&](std::size_t i) {
            const std::string stem = fs::path(in[i]).stem().string();
            try {
                throwIfInterrupted();
                const auto grid = makeParticle(loadMesh(in[i], args->particle.load(), printWarning), po);
                studies[i] = studyParticle(*grid, args->study, [&](const FireyFlow& f) {
                    char buf[160];
                    std::snprintf(buf, sizeof buf, "%s: %.2f %% mass loss, step %lld", stem.c_str(), 100.0 * f.massLoss(),
                                  (long long)f.steps());
                    progress.show(buf);
                    return !interrupted();
                });
                studies[i].name = stem;
            } catch (const Error& e) {
                const std::string msg = e.what();
                errors[i] = msg.rfind(in[i], 0) == 0 ? msg : in[i] + ": " + msg;
            } catch (const std::bad_alloc&) {
                errors[i] = in[i] + ": out of memory while studying (lower --resolution)";
            }
            progress.step(stem);
        });
        if (interrupted()) throw Error("interrupted: nothing written");
        for (const auto& e : errors)
            if (!e.empty()) throw Error(e);
        nlohmann::json settings = {{"inputs", in},
                                   {"levels_pct", args->study.abrasion.levelsPct},
                                   {"resolution_voxels_per_deq", po.resolution},
                                   {"density_kg_m3", po.density},
                                   {"apss", {{"filter_scale", args->study.apss.filterScale},
                                             {"spherical_parameter", args->study.apss.sphericalParameter},
                                             {"projection_accuracy", args->study.apss.projectionAccuracy},
                                             {"max_iterations", args->study.apss.maxIterations},
                                             {"curvature", "mean = k1 + k2 (1/m); r_a = 1/curvature (m)"}}},
                                   {"firey", {{"cfl", args->study.abrasion.flow.cfl},
                                              {"redistance_every_steps", args->study.abrasion.flow.redistanceEvery}}},
                                   {"grading_file", args->grading}};
        writeStudyOutputs(args->out, studies, settings);
        if (!grading.empty()) writeTextFile((fs::path(args->out) / "grading.csv").string(), gradingCsv(grading));
        std::cerr << "lsgrain: studied " << in.size() << " particle(s) at " << args->study.abrasion.levelsPct.size() + 1
                  << " levels; tables in " << args->out << " (study.csv, ra_histograms.csv, psd.csv), meshes in "
                  << args->out << "/meshes; figures: /usr/bin/python3 scripts/plot_study.py " << args->out << "\n";
    });
}

}  // namespace lsgrain::cli
