#include "lsgrain/study/study_files.h"

#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/for_each_input.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/particle.h"
#include "lsgrain/study/grading.h"
#include "lsgrain/study/study_outputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace lsgrain {

std::vector<std::string> expandMeshInputs(const std::vector<std::string>& in)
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

StudyFilesResult studyFiles(const std::vector<std::string>& inputs, const std::string& outDir, const StudyFilesOptions& o,
                            const Callbacks& cb)
{
    validate(o.particle);
    validate(o.load.clean);
    StudyOptions study = o.study;
    validateLevels(study.abrasion.levelsPct);
    validate(study.apss);
    study.density = o.particle.density;
    checkOutputFolder(outDir);  // before the work, not after
    const std::vector<GradingLimit> grading = o.gradingFile.empty() ? std::vector<GradingLimit>{} : readGrading(o.gradingFile);
    const auto in = expandMeshInputs(inputs);
    std::map<std::string, std::string> stems;
    for (const auto& f : in) {
        auto [it, fresh] = stems.emplace(fs::path(f).stem().string(), f);
        if (!fresh) throw Error(f + ": same file stem as " + it->second + " (outputs would collide)");
    }
    std::vector<ParticleStudy> studies(in.size());
    const std::vector<std::string> errors = forEachInput(in, cb, "studying", [&](std::size_t i, const std::string& stem) {
        const auto grid = makeParticle(loadMesh(in[i], o.load, cb.warn), o.particle);
        studies[i] = studyParticle(*grid, study, cb.within(stem));
        studies[i].name = stem;
    });
    cb.checkStop("during the study: nothing written");
    for (const auto& e : errors)
        if (!e.empty()) throw Error(e);
    const nlohmann::json settings = {{"inputs", in},
                                     {"levels_pct", study.abrasion.levelsPct},
                                     {"resolution_voxels_per_deq", o.particle.resolution},
                                     {"density_kg_m3", o.particle.density},
                                     {"apss", {{"filter_scale", study.apss.filterScale},
                                               {"spherical_parameter", study.apss.sphericalParameter},
                                               {"projection_accuracy", study.apss.projectionAccuracy},
                                               {"max_iterations", study.apss.maxIterations},
                                               {"curvature", "mean = k1 + k2 (1/m); r_a = 1/curvature (m)"}}},
                                     {"firey", {{"cfl", study.abrasion.flow.cfl},
                                                {"redistance_every_steps", study.abrasion.flow.redistanceEvery}}},
                                     {"grading_file", o.gradingFile}};
    writeStudyOutputs(outDir, studies, settings.dump(1) + "\n");
    if (!grading.empty()) writeTextFile((fs::path(outDir) / "grading.csv").string(), gradingCsv(grading));
    return {in, study.abrasion.levelsPct.size() + 1};
}

}  // namespace lsgrain
