#include "lsgrain/abrasion/write_abrasion.h"

#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/shape/measure_level_set.h"

#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

/// Staging folder removed on destruction unless everything was moved out.
struct Staging {
    fs::path path;
    explicit Staging(const fs::path& dir, const std::string& stem)
        : path(dir / ("." + stem + ".staging" + std::to_string(::getpid())))
    {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Staging()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

}  // namespace

std::vector<AbrasionRow> writeAbrasionOutputs(const std::string& dir, const std::string& stem,
                                              const std::vector<AbrasionLevel>& levels,
                                              const std::string& meshFormat, double density)
{
    if (meshFormat != "stl" && meshFormat != "obj" && meshFormat != "ply")
        throw Error("unknown mesh format '" + meshFormat + "' (use stl, obj or ply)");
    fs::create_directories(dir);
    Staging stage(dir, stem);
    std::vector<AbrasionRow> rows;
    openvdb::GridPtrVec grids;
    std::vector<std::string> files;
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
        saveMesh(levelSetToMesh(*lv.grid), (stage.path / mesh).string());
        files.push_back(mesh);
    }
    writeVdb((stage.path / (stem + ".vdb")).string(), grids);
    writeAbrasionCsv((stage.path / (stem + "_levels.csv")).string(), rows);
    writeAbrasionJson((stage.path / (stem + "_levels.json")).string(), rows);
    files.insert(files.end(), {stem + ".vdb", stem + "_levels.csv", stem + "_levels.json"});
    for (const auto& f : files) fs::rename(stage.path / f, fs::path(dir) / f);
    return rows;
}

}  // namespace lsgrain
