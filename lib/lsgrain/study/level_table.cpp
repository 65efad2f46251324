#include "lsgrain/study/level_table.h"

#include "lsgrain/error.h"
#include "lsgrain/triaxial_stage.h"
#include "lsgrain/io/csv_columns.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/shape/measure_level_set.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tbb/parallel_for.h>

namespace lsgrain {
namespace {

void meanSd(const std::vector<double>& x, double& mean, double& sd)
{
    mean = sd = 0;
    for (double v : x) mean += v;
    mean /= double(x.size());
    for (double v : x) sd += (v - mean) * (v - mean);
    sd = x.size() > 1 ? std::sqrt(sd / double(x.size() - 1)) : 0.0;  // sample s.d.
}

nlohmann::json readJson(const std::string& path)
{
    std::ifstream f(path);
    if (!f) throw Error(path + ": missing (the level's run did not finish)");
    try {
        return nlohmann::json::parse(f);
    } catch (const std::exception& e) {
        throw Error(path + ": not valid JSON");
    }
}

double get(const nlohmann::json& j, const std::string& path, const std::string& key)
{
    if (!j.contains(key) || !j[key].is_number()) throw Error(path + ": lacks " + key);
    return j[key].get<double>();
}

}  // namespace

ShapeSetStats shapeSetStats(const std::vector<std::string>& files, const std::string& grid, double density, const std::vector<double>& scales)
{
    std::vector<ShapeRecord> rec(files.size());
    std::vector<double> loss(files.size(), 0.0);
    tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
        const openvdb::FloatGrid::Ptr g = readLevelSet(files[i], grid);
        rec[i] = measureLevelSet(*g, density);
        if (auto m = g->getMetadata<openvdb::DoubleMetadata>("lsgrain_mass_loss_pct")) loss[i] = m->value();
    });
    ShapeSetStats s;
    s.shapes = int(files.size());
    std::vector<double> a, f, e;
    for (std::size_t i = 0; i < rec.size(); ++i) {
        a.push_back(rec[i].indices.alphaPDeg), f.push_back(rec[i].indices.flakiness), e.push_back(rec[i].indices.elongation);
        s.dMax = std::max(s.dMax, rec[i].indices.I * (scales.empty() ? 1.0 : scales[i]));
        s.massLossPct += loss[i] / double(rec.size());
    }
    meanSd(a, s.alphaMean, s.alphaSd);
    meanSd(f, s.flakinessMean, s.flakinessSd);
    meanSd(e, s.elongationMean, s.elongationSd);
    return s;
}

TableRow levelRow(double level, const ShapeSetStats& sh, double scale, const std::string& dir, double critStrain)
{
    const std::string sp = dir + "/summary.json", ap = dir + "/analysis/summary.json", tp = dir + "/timeseries.csv";
    const nlohmann::json s = readJson(sp), a = readJson(ap);
    if (!s.contains("critical_state")) throw Error(sp + ": lacks critical_state (the run did not reach eps1 " + num(critStrain) + ")");
    const nlohmann::json& sc = s["critical_state"];
    const nlohmann::json& ac = a["critical_state"];
    const CsvColumns ts = readCsvColumns(tp);
    const double d50 = get(s, sp, "D50_m"), dMax = sh.dMax * scale;
    // Critical-state and end-of-compression values from the time series.
    double coordC = 0, overlapC = 0, overlapEnd = 0, boxEnd[3] = {0, 0, 0};
    int n = 0;
    const auto& stage = ts.at("stage");
    const bool hasBox = ts.find("box_x_m") && ts.find("mean_overlap_m");
    if (!hasBox) throw Error(tp + ": lacks the box_*_m and mean_overlap_m columns (a run from before lsgrain 0.2)");
    for (std::size_t r = 0; r < stage.size(); ++r) {
        if (stage[r] == stageNumber(TriaxialStage::Compression)) {  // the last compression row: the end of compression
            for (int k = 0; k < 3; ++k) boxEnd[k] = ts.at(std::string("box_") + "xyz"[k] + "_m")[r];
            overlapEnd = ts.at("mean_overlap_m")[r] / d50;
        }
        if (stage[r] == stageNumber(TriaxialStage::Shear) && ts.at("eps1")[r] >= critStrain)
            coordC += ts.at("coordination")[r], overlapC += ts.at("mean_overlap_m")[r] / d50, ++n;
    }
    if (n == 0) throw Error(tp + ": no shear row with eps1 >= " + num(critStrain));
    coordC /= n, overlapC /= n;
    TableRow row{{"level_pct", level}, {"mass_loss_pct", sh.massLossPct}, {"shapes", sh.shapes}, {"particles", get(s, sp, "particles")},
                 {"alpha_p_mean_deg", sh.alphaMean}, {"alpha_p_sd_deg", sh.alphaSd}, {"flakiness_F_mean", sh.flakinessMean},
                 {"flakiness_F_sd", sh.flakinessSd}, {"elongation_E_mean", sh.elongationMean}, {"elongation_E_sd", sh.elongationSd},
                 {"D50_m", d50}, {"D_max_m", dMax}};
    for (int k = 0; k < 3; ++k) row.push_back({std::string("box_") + "xyz"[k] + "_end_compression_over_D_max", dMax > 0 ? boxEnd[k] / dMax : 0});
    row.insert(row.end(), {{"e0", get(s, sp, "e0")}, {"e_c", get(sc, sp, "e_c")}, {"phi_p_deg", get(s, sp, "phi_peak_deg")},
                           {"phi_c_deg", get(sc, sp, "phi_c_deg")}, {"q_over_p_c_with_walls", get(sc, sp, "q_over_p_c_with_walls")},
                           {"q_over_p_c_bodies", get(ac, ap, "q_over_p_bodies")}, {"eq11_sum_c", get(ac, ap, "anisotropy_sum")},
                           {"I_m_c", get(ac, ap, "I_m")}, {"I_m_c_mean_of_ratios", get(ac, ap, "mean_ft_over_fn")}, {"coordination_c", coordC},
                           {"mean_overlap_over_D50_end_compression", overlapEnd}, {"mean_overlap_over_D50_c", overlapC},
                           {"rigid", overlapEnd < 1e-3 && overlapC < 1e-3 ? 1.0 : 0.0},
                           {"max_inertial_number", get(s, sp, "max_inertial_number")},
                           {"max_inertial_number_current_height", get(s, sp, "max_inertial_number_current_height")}});
    if (s.contains("breakage")) {  // [breakage] on (study.breakage): what broke, B_g and B_r at the end
        const nlohmann::json& b = s["breakage"];
        row.insert(row.end(), {{"broken_grains", get(b, sp, "broken_grains")}, {"fines_mass_kg", get(b, sp, "fines_mass_kg")},
                               {"marsal_Bg_pct", get(b, sp, "marsal_Bg_percent")}, {"hardin_Br", get(b, sp, "hardin_Br")},
                               {"max_q_over_strength", get(b, sp, "max_q_over_strength")}});
    }
    for (const char* k : {"a_c", "a_n", "a_t", "a_cf", "a_s"}) row.push_back({std::string(k) + "_c", get(ac, ap, k)});
    for (auto it = ac.begin(); it != ac.end(); ++it)  // subnetworks per alpha_c group (Fig. 14)
        if ((it.key().rfind("w_", 0) == 0 || it.key().rfind("qp_", 0) == 0) && it->is_number())
            row.push_back({it.key() + "_c", it->get<double>()});
    return row;
}

std::string tableCsv(const std::vector<TableRow>& rows)
{
    std::ostringstream o;
    if (rows.empty()) return "";
    for (std::size_t k = 0; k < rows[0].size(); ++k) o << (k ? "," : "") << rows[0][k].first;
    o << "\n";
    char buf[32];
    for (const auto& r : rows) {
        for (std::size_t k = 0; k < r.size(); ++k) {
            std::snprintf(buf, sizeof buf, "%.9g", r[k].second);
            o << (k ? "," : "") << buf;
        }
        o << "\n";
    }
    return o.str();
}

std::string tableJson(const std::vector<TableRow>& rows)
{
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& r : rows) {
        nlohmann::ordered_json o;
        for (const auto& [k, v] : r) o[k] = v;
        j.push_back(o);
    }
    return j.dump(1) + "\n";
}

}  // namespace lsgrain
