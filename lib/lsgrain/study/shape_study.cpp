#include "lsgrain/study/shape_study.h"

#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/shape/measure_level_set.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

std::vector<double> raBinEdges()
{
    std::vector<double> e;
    for (int k = 0; k <= 40; ++k) e.push_back(1e-4 * std::pow(10.0, k / 10.0));
    return e;
}

ParticleStudy studyParticle(const openvdb::FloatGrid& fresh, const StudyOptions& options, const Callbacks& cb)
{
    validate(options.apss);
    ParticleStudy out;
    out.name = fresh.getName();
    const auto levels = abradeToLevels(fresh, options.abrasion, cb);
    const std::vector<double> edges = raBinEdges();
    for (const AbrasionLevel& lv : levels) {
        StudyLevel s;
        s.targetPct = lv.targetPct;
        s.massLossPct = lv.massLossPct;
        s.shape = measureLevelSet(*lv.grid, options.density);
        s.shape.name = out.name;
        s.surface = levelSetToMesh(*lv.grid);
        const ApssCurvatures c = apssCurvatures(s.surface, options.apss, cb);
        s.concaveFraction = concaveFraction(c);
        s.curvature.resize(s.surface.vertices.size());
        std::vector<double> ra;
        for (std::size_t v = 0; v < s.curvature.size(); ++v) {
            s.curvature[v] = c.value(v, CurvatureKind::Mean);
            if (s.curvature[v] > 0) ra.push_back(1.0 / s.curvature[v]);
        }
        std::sort(ra.begin(), ra.end());
        auto pct = [&](double q) { return ra.empty() ? 0.0 : ra[std::size_t(q * double(ra.size() - 1) + 0.5)]; };
        s.raP10 = pct(0.1);
        s.raP50 = pct(0.5);
        s.raP90 = pct(0.9);
        s.raHistogram.assign(edges.size() - 1, 0.0);
        for (double r : ra) {
            const auto it = std::upper_bound(edges.begin(), edges.end(), r);
            if (it == edges.begin() || it == edges.end()) continue;  // outside 0.1 mm .. 1 m
            s.raHistogram[std::size_t(it - edges.begin() - 1)] += 1.0 / double(ra.size());
        }
        out.levels.push_back(std::move(s));
    }
    return out;
}

}  // namespace lsgrain
