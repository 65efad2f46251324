#include "lsgrain/io/shape_json.h"

namespace lsgrain {

nlohmann::json shapeRecordJson(const ShapeRecord& r)
{
    const auto& m = r.mass;
    const auto& s = r.indices;
    nlohmann::json axes = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) axes.push_back({m.principalAxes(0, c), m.principalAxes(1, c), m.principalAxes(2, c)});
    return {{"name", r.name},
            {"source", r.source},
            {"resolution", r.resolution},
            {"voxel_m", r.voxelSize},
            {"volume_m3", m.volume},
            {"mass_kg", m.mass},
            {"density_kg_m3", m.density},
            {"deq_m", s.deq},
            {"centroid_m", {m.centroid.x(), m.centroid.y(), m.centroid.z()}},
            {"principal_moments_kg_m2", {m.principalMoments[0], m.principalMoments[1], m.principalMoments[2]}},
            {"principal_axes", axes},
            {"ellipsoid_axes_m", {{"L", s.L}, {"I", s.I}, {"S", s.S}}},
            {"flakiness_F", s.flakiness},
            {"elongation_E", s.elongation},
            {"zingg", s.zingg},
            {"alpha_p_deg", s.alphaPDeg},
            {"area_m2", s.area},
            {"sphericity", s.sphericity}};
}

}  // namespace lsgrain
