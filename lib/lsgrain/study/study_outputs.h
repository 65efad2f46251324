// writeStudyOutputs: the tables of a shape study (lsgrain study shapes), all staged in a hidden
// folder and renamed into `dir` together (no partial output):
//   study.csv / study.json   one row per particle and level: D_eq, F, E, alpha_p, sphericity,
//                            volume, area, r_a percentiles, concave fraction (units in the names)
//   ra_histograms.csv        fraction of convex vertices per r_a bin, per particle and level
//   psd.csv                  particle size distribution by D_eq (cumulative % passing by volume)
//   meshes/STEM_A30.0.ply    each level's surface with vertex properties curvature (1/m), r_a (m),
//                            and the curvature again as MeshLab's quality and colours
//   meshes/STEM_A30.0.vtp    the same surface for ParaView: point arrays curvature_1_per_m, r_a_m
//   settings.json            `settingsJson` as given: the run's options (read by the plotting script)
#pragma once
#include "lsgrain/study/shape_study.h"

#include <string>
#include <vector>

namespace lsgrain {

void writeStudyOutputs(const std::string& dir, const std::vector<ParticleStudy>& studies, const std::string& settingsJson);

}  // namespace lsgrain
