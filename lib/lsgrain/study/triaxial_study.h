// runTriaxialStudy: the paper's study as one call (section 5). The fresh shape set is
// abraded once to every level (abradeFiles, into DIR/abrasion; or an `lsgrain abrade` folder is
// reused), then each level runs the same triaxial test (same seed, count and protocol, the shapes
// being that level's grids) in its own run folder DIR/A20.0/ and is analysed (analyzeRun), and
// the levels are joined in DIR/levels.csv and levels.json (level_table.h). With study.seeds every
// level runs once per seed in DIR/A20.0/seed_S, runs.csv/.json hold every run's row and
// levels.csv each level's means with s.d. and 95 % half-widths (study/seed_statistics.h). DIR/study.json holds
// the settings. Levels run one after another, each on every thread, or `levels_at_once` side by
// side, the threads shared (quicker for small specimens; the same results: docs/study_triaxial.md);
// callbacks are then called from several threads and must be thread-safe.
// Resume: finished levels are kept, a level with a checkpoint resumes bit-identically, the
// abrasion is not redone. Every check of the config, the shape folder or the reused abrasion
// folder runs before anything is written. Progress (progress.h): stage "abrasion" per shape file,
// then per level (item "A20.0") "compression", "shear", "analysis", done of total in "levels"
// (a level's fraction included) with the whole study's time left. A stop writes the running
// level's checkpoint and throws Interrupted. `engine` (optional) makes each level's engine, e.g.
// LIGGGHTS over MPI (lsgrain-liggghts study triaxial; docs/scale-out.md): the same outputs.
#pragma once
#include "lsgrain/progress.h"
#include "lsgrain/triaxial/triaxial_engine.h"
#include "lsgrain/study/level_table.h"
#include "lsgrain/study/triaxial_study_config.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lsgrain {

struct TriaxialStudyResult {
    std::vector<TableRow> rows;      ///< levels.csv (with study.seeds: each level's means over its seeds)
    std::vector<TableRow> runs;      ///< runs.csv with study.seeds: every run's own row (a "seed" column); else rows
    std::string dir;
};

TriaxialStudyResult runTriaxialStudy(const TriaxialStudyConfig& config, const std::string& dir, bool resume,
                                     const Callbacks& callbacks = {},
                                     const std::function<std::shared_ptr<TriaxialEngine>()>& engine = {});

}  // namespace lsgrain
