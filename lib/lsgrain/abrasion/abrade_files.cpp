#include "lsgrain/abrasion/abrade_files.h"

#include "lsgrain/abrasion/write_abrasion.h"
#include "lsgrain/for_each_input.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/particle.h"

#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

void checkBatch(const std::vector<std::string>& in, const std::string& outDir, const AbradeFilesOptions& o)
{
    validate(o.particle);
    validate(o.load.clean);
    validateLevels(o.abrasion.levelsPct);
    validate(o.abrasion.flow);
    if (o.meshFormat != "stl" && o.meshFormat != "obj" && o.meshFormat != "ply")
        throw Error("unknown mesh format '" + o.meshFormat + "' (use stl, obj or ply)");
    if (o.particle.voxelSize <= 0.0 && o.particle.resolution < 20)
        throw Error("resolution " + std::to_string(o.particle.resolution) + " is too coarse for abrasion (need at least 20 voxels per D_eq)");
    if (in.empty()) throw Error("no input to abrade");
    std::map<std::string, std::string> stems;  // outputs are named by stem: they must differ
    std::vector<fs::path> outputs{fs::path(outDir) / "abrasion.csv", fs::path(outDir) / "abrasion.json"};
    for (const auto& f : in) {
        const std::string stem = fs::path(f).stem().string();
        auto [it, fresh] = stems.emplace(stem, f);
        if (!fresh) throw Error(f + ": same file stem as " + it->second + " (outputs would collide)");
        for (const std::string& tail : std::vector<std::string>{".vdb", "_levels.csv", "_levels.json", "_" + levelName(0.0) + "." + o.meshFormat})
            outputs.push_back(fs::path(outDir) / (stem + tail));
        for (double pct : o.abrasion.levelsPct) outputs.push_back(fs::path(outDir) / (stem + "_" + levelName(pct) + "." + o.meshFormat));
    }
    std::error_code ec;
    for (const auto& out : outputs)
        for (const auto& f : in)
            if (fs::exists(out, ec) && fs::equivalent(out, f, ec)) throw Error(f + ": is an input and would be overwritten by the outputs");
}

openvdb::FloatGrid::Ptr loadParticle(const std::string& path, const AbradeFilesOptions& o, const WarningSink& warn)
{
    if (fs::path(path).extension() == ".vdb") return readLevelSets(path, warn).front();
    const LoadedMesh mesh = loadMesh(path, o.load, warn);
    if (o.particle.voxelSize > 0.0) {
        const double n = equivalentDiameter(mesh.report.volume) / o.particle.voxelSize;
        if (n < 20.0)
            throw Error(path + ": particle too small for the voxel size (D_eq/voxel = " + num(n) + ", abrasion needs at least 20)");
    }
    return makeParticle(mesh, o.particle);
}

}  // namespace

AbradeFilesResult abradeFiles(const std::vector<std::string>& in, const std::string& outDir, const AbradeFilesOptions& o,
                              const Callbacks& cb)
{
    checkBatch(in, outDir, o);
    StagingFolder stage(outDir);
    std::vector<std::vector<AbrasionRow>> rows(in.size());
    const std::vector<std::string> errors = forEachInput(in, cb, "abrading", [&](std::size_t i, const std::string& stem) {
        const auto grid = loadParticle(in[i], o, cb.warn);
        const auto levels = abradeToLevels(*grid, o.abrasion, cb.within(stem));
        rows[i] = writeAbrasionOutputs(stage.path(), stem, levels, o.meshFormat, o.particle.density);
    });
    cb.checkStop("during the abrasion: nothing written");
    AbradeFilesResult r;
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (errors[i].empty()) {
            r.rows.insert(r.rows.end(), rows[i].begin(), rows[i].end());
            r.written.push_back(fs::path(in[i]).stem().string());
        } else if (o.skipBad) {
            warn(cb.warn, "skipped " + errors[i]);
            r.skipped.push_back(errors[i]);
        } else {
            throw Error(errors[i]);
        }
    }
    if (r.written.empty()) throw Error("no input could be abraded");
    writeAbrasionCsv(stage.file("abrasion.csv"), r.rows);
    writeAbrasionJson(stage.file("abrasion.json"), r.rows);
    stage.commit();
    return r;
}

}  // namespace lsgrain
