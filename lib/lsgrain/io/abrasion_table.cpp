#include "lsgrain/io/abrasion_table.h"

#include "lsgrain/io/shape_json.h"
#include "lsgrain/io/text_file.h"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace lsgrain {

std::string abrasionCsv(const std::vector<AbrasionRow>& rows)
{
    std::ostringstream o;
    o << "particle,level_pct,mass_loss_pct,flow_time_s,steps,b_m3_per_s,volume_m3,mass_kg,deq_m,"
         "L_m,I_m,S_m,flakiness_F,elongation_E,zingg,alpha_p_deg,area_m2,sphericity\n";
    o << std::setprecision(10);
    for (const auto& r : rows) {
        const auto& s = r.shape.indices;
        o << r.particle << ',' << r.targetPct << ',' << r.massLossPct << ',' << r.time << ',' << r.steps << ',' << r.b
          << ',' << r.shape.mass.volume << ',' << r.shape.mass.mass << ',' << s.deq << ',' << s.L << ',' << s.I << ','
          << s.S << ',' << s.flakiness << ',' << s.elongation << ',' << s.zingg << ',' << s.alphaPDeg << ',' << s.area
          << ',' << s.sphericity << '\n';
    }
    return o.str();
}

void writeAbrasionCsv(const std::string& path, const std::vector<AbrasionRow>& rows)
{
    writeTextFile(path, abrasionCsv(rows));
}

void writeAbrasionJson(const std::string& path, const std::vector<AbrasionRow>& rows)
{
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& r : rows)
        arr.push_back({{"particle", r.particle},
                       {"level_pct", r.targetPct},
                       {"mass_loss_pct", r.massLossPct},
                       {"flow_time_s", r.time},
                       {"steps", r.steps},
                       {"b_m3_per_s", r.b},
                       {"shape", shapeRecordJson(r.shape)}});
    writeTextFile(path, nlohmann::json{{"lsgrain_abrasion", arr}}.dump(2) + "\n");
}

}  // namespace lsgrain
