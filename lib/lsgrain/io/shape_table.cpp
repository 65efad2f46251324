#include "lsgrain/io/shape_table.h"

#include "lsgrain/error.h"
#include "lsgrain/io/shape_json.h"
#include "lsgrain/io/text_file.h"

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace lsgrain {
namespace {

std::string csvField(const std::string& s)
{
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

std::string shapeCsv(const std::vector<ShapeRecord>& rows)
{
    std::ostringstream o;
    o << "name,source,resolution,voxel_m,volume_m3,mass_kg,density_kg_m3,deq_m,"
         "centroid_x_m,centroid_y_m,centroid_z_m,I1_kg_m2,I2_kg_m2,I3_kg_m2,"
         "axis1_x,axis1_y,axis1_z,axis2_x,axis2_y,axis2_z,axis3_x,axis3_y,axis3_z,"
         "L_m,I_m,S_m,flakiness_F,elongation_E,zingg,alpha_p_deg,area_m2,sphericity\n";
    o << std::setprecision(10);
    for (const auto& r : rows) {
        const auto& m = r.mass;
        const auto& s = r.indices;
        o << csvField(r.name) << ',' << csvField(r.source) << ',' << r.resolution << ',' << r.voxelSize << ','
          << m.volume << ',' << m.mass << ',' << m.density << ',' << s.deq << ',' << m.centroid.x() << ','
          << m.centroid.y() << ',' << m.centroid.z() << ',' << m.principalMoments[0] << ','
          << m.principalMoments[1] << ',' << m.principalMoments[2];
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 3; ++i) o << ',' << m.principalAxes(i, c);
        o << ',' << s.L << ',' << s.I << ',' << s.S << ',' << s.flakiness << ',' << s.elongation << ','
          << s.zingg << ',' << s.alphaPDeg << ',' << s.area << ',' << s.sphericity << '\n';
    }
    return o.str();
}

void writeShapeCsv(const std::string& path, const std::vector<ShapeRecord>& rows) { writeTextFile(path, shapeCsv(rows)); }

void writeShapeJson(const std::string& path, const std::vector<ShapeRecord>& rows)
{
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& r : rows) arr.push_back(shapeRecordJson(r));
    writeTextFile(path, nlohmann::json{{"lsgrain_shape", arr}}.dump(2) + "\n");
}

}  // namespace lsgrain
