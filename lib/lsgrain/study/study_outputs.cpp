#include "lsgrain/study/study_outputs.h"

#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/error.h"
#include "lsgrain/io/ply_scalars.h"
#include "lsgrain/io/shape_json.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vtp_surface.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

std::string cell(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

}  // namespace

void writeStudyOutputs(const std::string& dir, const std::vector<ParticleStudy>& studies, const std::string& settingsJson)
{
    StagingFolder staging(dir);
    const fs::path stage(staging.path());
    fs::create_directories(stage / "meshes");

    std::ostringstream csv, hist, psd;
    csv << "particle,level_pct,mass_loss_pct,deq_m,volume_m3,area_m2,flakiness_F,elongation_E,zingg,alpha_p_deg,"
           "sphericity,concave_fraction,r_a_convex_p10_m,r_a_convex_p50_m,r_a_convex_p90_m\n";
    const std::vector<double> edges = raBinEdges();
    hist << "particle,level_pct";
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) hist << ",r_a_" << cell(edges[b]) << "_" << cell(edges[b + 1]) << "_m";
    hist << "\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const ParticleStudy& p : studies)
        for (const StudyLevel& s : p.levels) {
            const ShapeIndices& x = s.shape.indices;
            csv << p.name << "," << cell(s.targetPct) << "," << cell(s.massLossPct) << "," << cell(x.deq) << ","
                << cell(s.shape.mass.volume) << "," << cell(x.area) << "," << cell(x.flakiness) << "," << cell(x.elongation) << ","
                << x.zingg << "," << cell(x.alphaPDeg) << "," << cell(x.sphericity) << "," << cell(s.concaveFraction) << ","
                << cell(s.raP10) << "," << cell(s.raP50) << "," << cell(s.raP90) << "\n";
            hist << p.name << "," << cell(s.targetPct);
            for (double h : s.raHistogram) hist << "," << cell(h);
            hist << "\n";
            nlohmann::json j = {{"particle", p.name}, {"level_pct", s.targetPct}, {"mass_loss_pct", s.massLossPct},
                                {"concave_fraction", s.concaveFraction}, {"r_a_convex_p10_m", s.raP10},
                                {"r_a_convex_p50_m", s.raP50}, {"r_a_convex_p90_m", s.raP90},
                                {"r_a_histogram_fraction", s.raHistogram}, {"shape", shapeRecordJson(s.shape)}};
            rows.push_back(j);
            std::vector<double> ra(s.curvature.size());
            for (std::size_t v = 0; v < ra.size(); ++v) ra[v] = 1.0 / s.curvature[v];
            const fs::path mesh = stage / "meshes" / (p.name + "_" + levelName(s.targetPct));
            writePlyWithScalars(mesh.string() + ".ply", s.surface, {{"curvature", s.curvature}, {"r_a", ra}}, "curvature");  // MeshLab
            writeVtpSurface(mesh.string() + ".vtp", s.surface, {{"curvature_1_per_m", s.curvature}, {"r_a_m", ra}});         // ParaView
        }
    // Size distribution of the fresh particles: cumulative % passing by volume at each D_eq.
    std::vector<std::pair<double, double>> dv;
    for (const ParticleStudy& p : studies)
        if (!p.levels.empty()) dv.emplace_back(p.levels.front().shape.indices.deq, p.levels.front().shape.mass.volume);
    std::sort(dv.begin(), dv.end());
    double total = 0, acc = 0;
    for (const auto& d : dv) total += d.second;
    psd << "deq_m,volume_m3,cumulative_passing_pct\n";
    for (const auto& d : dv) {
        acc += d.second;
        psd << cell(d.first) << "," << cell(d.second) << "," << cell(100.0 * acc / total) << "\n";
    }
    nlohmann::json edgesJson = edges;
    writeTextFile((stage / "study.csv").string(), csv.str());
    writeTextFile((stage / "study.json").string(), nlohmann::json({{"r_a_bin_edges_m", edgesJson}, {"rows", rows}}).dump(1) + "\n");
    writeTextFile((stage / "ra_histograms.csv").string(), hist.str());
    writeTextFile((stage / "psd.csv").string(), psd.str());
    writeTextFile((stage / "settings.json").string(), settingsJson);
    staging.commit();
}

}  // namespace lsgrain
