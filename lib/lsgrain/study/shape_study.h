// studyParticle: the shape-evolution study of one particle (paper sections 2.1, 3.2, Figs. 4-6):
// abrade it to the mass-loss levels (abradeToLevels), and at every level (0 % included) measure
// the shape indices (measureLevelSet) and the APSS curvature of the zero iso-surface's vertices
// (apssCurvatures): concave fraction, percentiles and histogram of the asperity radius
// r_a = 1/(k1 + k2) of the convex vertices. Units: m, 1/m; percentages in %.
#pragma once
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/defaults.h"
#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/mesh/mesh.h"
#include "lsgrain/shape/shape_record.h"

#include <functional>
#include <string>
#include <vector>

namespace lsgrain {

struct StudyOptions {
    AbrasionOptions abrasion;
    ApssOptions apss;
    double density = kDefaultDensity;  ///< kg/m^3
};

/// Log-spaced r_a histogram bin edges, m: 0.1 mm to 1 m, 10 bins per decade.
std::vector<double> raBinEdges();

struct StudyLevel {
    double targetPct = 0, massLossPct = 0;  ///< %
    ShapeRecord shape;
    double concaveFraction = 0;             ///< of the vertices with a defined curvature
    double raP10 = 0, raP50 = 0, raP90 = 0; ///< r_a percentiles over the convex vertices, m
    std::vector<double> raHistogram;        ///< fraction of convex vertices per raBinEdges() bin
    Mesh surface;                           ///< zero iso-surface, m
    std::vector<double> curvature;          ///< k1 + k2 per surface vertex, 1/m (NaN: undefined)
};

struct ParticleStudy {
    std::string name;
    std::vector<StudyLevel> levels;  ///< 0 % first, then the abrasion levels
};

/// Progress and stop as abradeToLevels (progress.h); a stop throws Interrupted.
ParticleStudy studyParticle(const openvdb::FloatGrid& fresh, const StudyOptions& options, const Callbacks& callbacks = {});

}  // namespace lsgrain
