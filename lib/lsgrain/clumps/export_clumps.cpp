#include "lsgrain/clumps/export_clumps.h"

#include "lsgrain/clumps/clump_formats.h"
#include "lsgrain/clumps/clump_frame.h"
#include "lsgrain/clumps/clump_level_set.h"
#include "lsgrain/clumps/sphere_clump.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/particle.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tbb/parallel_for.h>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

struct Item {
    std::string name, source;
    openvdb::FloatGrid::Ptr grid;  ///< null: a mesh, made a level set in the loop
};

void addVdb(const std::string& path, std::vector<Item>& items)
{
    const auto grids = readLevelSets(path);
    const std::string stem = fs::path(path).stem().string();
    for (const auto& g : grids) items.push_back({grids.size() == 1 ? stem : stem + "_" + g->getName(), path, g});
}

std::vector<Item> expandInputs(const std::vector<std::string>& in)
{
    if (in.empty()) throw Error("no input to export");
    std::vector<Item> items;
    for (const auto& path : in) {
        if (fs::is_directory(path)) {
            std::vector<std::string> vdbs;
            for (const auto& e : fs::directory_iterator(path))
                if (e.is_regular_file() && e.path().extension() == ".vdb" && e.path().filename().string()[0] != '.')
                    vdbs.push_back(e.path().string());
            std::sort(vdbs.begin(), vdbs.end());
            if (vdbs.empty()) throw Error(path + ": no .vdb file in this folder (an lsgrain abrade folder holds one per particle)");
            for (const auto& v : vdbs) addVdb(v, items);
        } else if (fs::path(path).extension() == ".vdb") {
            addVdb(path, items);
        } else {
            items.push_back({fs::path(path).stem().string(), path, nullptr});
        }
    }
    std::map<std::string, std::string> names;
    for (const auto& it : items) {
        auto [at, fresh] = names.emplace(it.name, it.source);
        if (!fresh) throw Error(it.source + ": clump name '" + it.name + "' also comes from " + at->second + " (outputs would collide)");
    }
    return items;
}

bool wants(const ExportClumpsOptions& o, const char* format)
{
    return std::find(o.formats.begin(), o.formats.end(), format) != o.formats.end();
}

std::string fixId(std::string s)
{
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

void writeClump(const StagingFolder& stage, const ClumpExportRow& row, const openvdb::FloatGrid& clumpGrid, const ExportClumpsOptions& o)
{
    ClumpBody body;
    body.name = fixId(row.name);
    body.density = o.particle.density;
    body.volume = row.fidelity.clump.volume;
    const MassProperties& mp = row.fidelity.clump;
    if (o.gridFrame) {
        body.spheres = row.clump.spheres;
        body.inertia = mp.inertia;
        body.centroid = mp.centroid;
    } else {
        body.spheres = toBodyFrame(row.clump.spheres, mp);
        body.inertia = mp.principalMoments.asDiagonal();
    }
    const std::string& n = row.name;
    if (wants(o, "csv")) writeTextFile(stage.file(n + "_spheres.csv"), clumpSpheresCsv(body));
    if (wants(o, "liggghts")) {
        writeTextFile(stage.file(n + ".multisphere"), liggghtsSpheres(body));
        writeTextFile(stage.file(n + "_liggghts.in"), liggghtsTemplate(body, n + ".multisphere"));
    }
    if (wants(o, "yade")) writeTextFile(stage.file(n + "_yade.py"), yadeClump(body));
    if (wants(o, "pfc")) writeTextFile(stage.file(n + "_pfc.p3dat"), pfcClumpTemplate(body));
    if (wants(o, "vdb")) writeVdb(stage.file(n + "_clump.vdb"), openvdb::GridPtrVec{clumpGrid.deepCopyGrid()});
}

ClumpExportRow exportOne(const Item& item, const StagingFolder& stage, const ExportClumpsOptions& o, const Callbacks& cb)
{
    const auto t0 = std::chrono::steady_clock::now();
    openvdb::FloatGrid::Ptr grid = item.grid;
    if (!grid) grid = makeParticle(loadMesh(item.source, o.load, cb.warn), o.particle);
    ClumpExportRow row;
    row.name = item.name;
    row.source = item.source;
    row.grid = grid->getName();
    row.voxel = grid->voxelSize()[0];
    row.clump = sphereClump(*grid, o.clump);
    const auto clumpGrid = clumpLevelSet(row.clump.spheres, grid->transform(), grid->background() / row.voxel, item.name + "_clump");
    row.fidelity = clumpFidelity(*grid, row.clump.spheres, *clumpGrid, o.particle.density, o.clump.epsilonVoxels);
    writeClump(stage, row, *clumpGrid, o);
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return row;
}

}  // namespace

void validateClumpFormats(const std::vector<std::string>& formats)
{
    if (formats.empty()) throw Error("--formats: no format given (csv, liggghts, yade, pfc, vdb)");
    for (const auto& f : formats)
        if (f != "csv" && f != "liggghts" && f != "yade" && f != "pfc" && f != "vdb")
            throw Error("--formats: unknown format '" + f + "' (use csv, liggghts, yade, pfc, vdb)");
}

std::vector<ClumpExportRow> exportClumps(const std::vector<std::string>& in, const std::string& outDir, const ExportClumpsOptions& o,
                                         const Callbacks& cb)
{
    validate(o.clump);
    validate(o.particle);
    validateClumpFormats(o.formats);
    checkOutputFolder(outDir);
    const std::vector<Item> items = expandInputs(in);
    StagingFolder stage(outDir);
    std::vector<ClumpExportRow> rows(items.size());
    std::vector<std::string> errors(items.size());
    std::atomic<bool> stopped{false};
    tbb::parallel_for(std::size_t(0), items.size(), [&](std::size_t i) {
        try {
            if (cb.stopping()) { stopped = true; return; }
            rows[i] = exportOne(items[i], stage, o, cb.within(items[i].name));
            cb.done(items[i].name);
        } catch (const Error& e) {
            const std::string msg = e.what();
            errors[i] = msg.rfind(items[i].source, 0) == 0 ? msg : items[i].source + ": " + msg;
        } catch (const std::bad_alloc&) {
            errors[i] = items[i].source + ": out of memory while making the clump (lower the resolution)";
        }
    });
    if (stopped) throw Interrupted("interrupted while making clumps: nothing written");
    for (const auto& e : errors)
        if (!e.empty()) throw Error(e);
    writeTextFile(stage.file("clumps.csv"), clumpTableCsv(rows));
    stage.commit();
    return rows;
}

std::string clumpTableCsv(const std::vector<ClumpExportRow>& rows)
{
    std::string out =
        "name,source,grid,voxel_m,spheres,stop_rule,r_min_m,r_max_m,volume_grain_m3,volume_clump_m3,volume_error,"
        "I1_grain_kg_m2,I2_grain_kg_m2,I3_grain_kg_m2,I1_clump_kg_m2,I2_clump_kg_m2,I3_clump_kg_m2,inertia_error,"
        "alpha_p_grain_deg,alpha_p_clump_deg,alpha_p_error_deg,surface_error_m\n";
    char b[64];
    const auto g = [&](double v) { std::snprintf(b, sizeof b, ",%.9g", v); return std::string(b); };
    for (const auto& r : rows) {
        double rmin = 1e300, rmax = 0;
        for (const auto& s : r.clump.spheres) { rmin = std::min(rmin, s.radius); rmax = std::max(rmax, s.radius); }
        const ClumpFidelity& f = r.fidelity;
        out += r.name + "," + r.source + "," + r.grid + g(r.voxel) + "," + std::to_string(r.clump.spheres.size()) + "," + r.clump.stopRule +
               g(rmin) + g(rmax) + g(f.grain.volume) + g(f.clump.volume) + g(f.volumeError);
        for (int a = 0; a < 3; ++a) out += g(f.grain.principalMoments[a]);
        for (int a = 0; a < 3; ++a) out += g(f.clump.principalMoments[a]);
        out += g(f.inertiaError) + g(f.alphaGrainDeg) + g(f.alphaClumpDeg) + g(f.alphaErrorDeg) + g(f.surfaceError) + "\n";
    }
    return out;
}

}  // namespace lsgrain
