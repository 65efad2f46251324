#include "lsgrain/abrasion/write_abrasion.h"

#include "lsgrain/error.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/shape/measure_level_set.h"

namespace lsgrain {

std::vector<AbrasionRow> writeAbrasionOutputs(const std::string& dir, const std::string& stem,
                                              const std::vector<AbrasionLevel>& levels,
                                              const std::string& meshFormat, double density)
{
    if (meshFormat != "stl" && meshFormat != "obj" && meshFormat != "ply")
        throw Error("unknown mesh format '" + meshFormat + "' (use stl, obj or ply)");
    StagingFolder stage(dir);
    std::vector<AbrasionRow> rows;
    openvdb::GridPtrVec grids;
    for (const auto& lv : levels) {
        AbrasionRow r;
        r.particle = stem;
        r.targetPct = lv.targetPct;
        r.massLossPct = lv.massLossPct;
        r.time = lv.time;
        r.steps = lv.steps;
        if (auto b = lv.grid->getMetadata<openvdb::DoubleMetadata>("lsgrain_b_m3_per_s")) r.b = b->value();
        r.shape = measureLevelSet(*lv.grid, density);
        rows.push_back(r);
        grids.push_back(lv.grid);
        const std::string mesh = stem + "_" + levelName(lv.targetPct) + "." + meshFormat;
        saveMesh(levelSetToMesh(*lv.grid), stage.file(mesh), "lsgrain " + stem + " " + levelName(lv.targetPct) + ", metres");
    }
    writeVdb(stage.file(stem + ".vdb"), grids);
    writeAbrasionCsv(stage.file(stem + "_levels.csv"), rows);
    writeAbrasionJson(stage.file(stem + "_levels.json"), rows);
    stage.commit();
    return rows;
}

}  // namespace lsgrain
