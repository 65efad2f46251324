#include "lsgrain/study/study_estimate.h"

#include "lsgrain/dem/shape_library.h"

#include <cmath>

namespace lsgrain {

StudyEstimate estimateStudy(const TriaxialStudyConfig& s, double available)
{
    const TriaxialConfig& c = s.triaxial;
    ShapeLibraryOptions so;  // as TriaxialRun loads the shapes
    so.grid = c.grid, so.scale = c.scale, so.scales = c.fileScales, so.density = c.density * c.densityScaling, so.nodes = c.nodes;
    so.resolution = c.resolution, so.units = parseLengthUnit(c.units);
    const auto shapes = loadShapeLibrary(c.files, so);
    std::vector<int> which;
    const int n = c.count > 0 ? c.count : c.copies * int(shapes.size());
    for (int i = 0; i < n; ++i) which.push_back(i % int(shapes.size()));
    StudyEstimate e;
    e.fresh = estimateTriaxialRun(c, shapes, which, available);
    const std::vector<unsigned> seeds = s.seeds.empty() ? std::vector<unsigned>{c.seed} : s.seeds;
    for (double level : s.levelsPct) {
        const double f = std::sqrt(1 - level / 100);  // dt of the level against the fresh set's
        for (unsigned seed : seeds) {
            StudyEstimateRun r;
            r.levelPct = level, r.seed = seed, r.dt = e.fresh.dt * f;
            r.shearSteps = e.fresh.shearSteps / f, r.shearSeconds = e.fresh.shearSeconds / f;
            e.shearSteps += r.shearSteps, e.shearSeconds += r.shearSeconds;
            e.runs.push_back(r);
        }
    }
    return e;
}

}  // namespace lsgrain
