#include "lsgrain/study/triaxial_study.h"

#include "lsgrain/abrasion/abrade_files.h"
#include "lsgrain/critical_state.h"
#include "lsgrain/error.h"
#include "lsgrain/io/check_vdb_file.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/micro/analyze_run.h"
#include "lsgrain/study/seed_statistics.h"
#include "lsgrain/triaxial/effective_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>
#include <thread>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

/// Sorted .vdb files of an abrasion folder; each must hold every level's grid.
std::vector<std::string> abradedShapes(const std::string& dir, const std::vector<double>& levels)
{
    std::vector<std::string> vdbs;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ".vdb") vdbs.push_back(e.path().string());
    if (vdbs.empty()) throw Error(dir + ": abrasion folder holds no .vdb file");
    std::sort(vdbs.begin(), vdbs.end());
    for (const auto& f : vdbs) {
        std::vector<std::string> names;  // from the file's structure: no grid is loaded here
        for (const auto& e : checkVdbFile(f))
            if (e.isFloat) names.push_back(e.name);
        for (double l : levels)
            if (std::find(names.begin(), names.end(), levelName(l)) == names.end())
                throw Error(f + ": has no grid " + levelName(l) + " (the abrasion folder lacks level " + num(l) + " %)");
    }
    return vdbs;
}

/// With shapes.set: the scale of each abraded shape, found by its name (stone_003.vdb from
/// stone_003.obj); empty without a set.
std::vector<double> abradedScales(const TriaxialConfig& c, const std::vector<std::string>& abraded)
{
    std::vector<double> scales;
    if (c.fileScales.empty()) return scales;
    for (const std::string& a : abraded) {
        const std::string stem = fs::path(a).stem().string();
        std::size_t k = 0;
        while (k < c.files.size() && fs::path(c.files[k]).stem().string() != stem) ++k;
        if (k == c.files.size()) throw Error(a + ": no shape of " + c.shapeSet + " has this name (an abrasion folder of another set?)");
        scales.push_back(c.fileScales[k]);
    }
    return scales;
}

/// Mesh files of the [shapes] set (the config has expanded folders already).
std::vector<std::string> freshShapes(const TriaxialConfig& c)
{
    for (const auto& f : c.files)
        if (!fs::is_regular_file(f)) throw Error(f + ": cannot read shape file");
    return c.files;
}

/// One triaxial run of the study: a level, with one of study.seeds where it has them.
struct StudyRun {
    std::size_t level = 0;
    bool seeded = false;
    unsigned seed = 0;
    std::string name;  ///< A20.0, or A20.0/seed_3: the run folder under the study's and the progress item
};

std::vector<StudyRun> studyRuns(const TriaxialStudyConfig& c)
{
    std::vector<StudyRun> runs;
    for (std::size_t i = 0; i < c.levelsPct.size(); ++i) {
        if (c.seeds.empty()) runs.push_back({i, false, c.triaxial.seed, levelName(c.levelsPct[i])});
        for (unsigned s : c.seeds) runs.push_back({i, true, s, levelName(c.levelsPct[i]) + "/seed_" + std::to_string(s)});
    }
    return runs;
}

bool levelFinished(const std::string& runDir)
{
    std::ifstream f(runDir + "/summary.json");
    if (!f || !fs::exists(runDir + "/analysis/summary.json")) return false;
    try {
        return nlohmann::json::parse(f).value("stage", "") == "done";
    } catch (const std::exception&) {
        return false;
    }
}

nlohmann::json settingsJson(const TriaxialStudyConfig& c, const std::string& abrasionDir)
{
    return {{"config", c.triaxial.path}, {"levels_pct", c.levelsPct}, {"seeds", c.seeds}, {"abrasion_folder", abrasionDir},
            {"abrasion_reused", !c.abrasionDir.empty()}, {"firey", {{"cfl", c.flow.cfl}, {"redistance_every", c.flow.redistanceEvery}}},
            {"critical_state", "mean over eps1 >= " + num(kCriticalStateStrain)}};
}

/// Levels side by side: `atOnce` threads take the pending levels in turn, each in a task arena of
/// its share of the threads. A failing level stops the others (they write their checkpoints); the
/// first real error is rethrown, else the first Interrupted. Callbacks must be thread-safe.
void runLevelsSideBySide(const std::vector<std::size_t>& pending, int atOnce, const std::function<bool()>& stop,
                         const std::function<void(std::size_t, const std::function<bool()>&)>& runLevel)
{
    const int threads = std::max(1, tbb::this_task_arena::max_concurrency());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex m;
    std::exception_ptr error, interrupted;
    const std::function<bool()> stopAll = [&] { return failed.load() || (stop && stop()); };
    auto worker = [&](int w) {
        tbb::task_arena arena(std::max(1, threads / atOnce + (w < threads % atOnce ? 1 : 0)));
        for (std::size_t k = next++; k < pending.size() && !failed.load(); k = next++) {
            try {
                arena.execute([&] { runLevel(pending[k], stopAll); });
            } catch (const Interrupted&) {
                std::lock_guard<std::mutex> lock(m);
                if (!interrupted) interrupted = std::current_exception();
                failed = true;
            } catch (...) {
                std::lock_guard<std::mutex> lock(m);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < atOnce; ++w) pool.emplace_back(worker, w);
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    if (interrupted) std::rethrow_exception(interrupted);
}

/// The study's progress: each level's fraction done, summed over the levels (thread-safe).
class StudyProgress {
public:
    StudyProgress(const TriaxialStudyConfig& c, const Callbacks& cb, const std::vector<StudyRun>& runs)
        : c_(c), cb_(cb), runs_(runs), fraction_(runs.size(), 0.0), t0_(std::chrono::steady_clock::now()) {}
    void finished(std::size_t i) { fraction_[i] = 1.0; }
    void report(std::size_t i, const std::string& stage, double eps1, double levelFraction, double stepsPerSecond)
    {
        if (!cb_.progress) return;
        std::lock_guard<std::mutex> lock(mutex_);
        fraction_[i] = levelFraction;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        const int levels = int(fraction_.size());
        double done = 0;
        for (double f : fraction_) done += f;
        const double level = c_.levelsPct[runs_[i].level];
        Progress p{stage, runs_[i].name, done, double(levels), c_.seeds.empty() ? "levels" : "runs", -1, ""};
        if (p.done > 0.02) p.remainingSeconds = elapsed / p.done * (p.total - p.done);
        char buf[240], rate[48] = "", left[48] = "";
        if (stepsPerSecond > 0) std::snprintf(rate, sizeof rate, ", %.0f steps/s", stepsPerSecond);
        if (p.remainingSeconds >= 0) std::snprintf(left, sizeof left, ", study %.0f min left", p.remainingSeconds / 60);
        const std::string seed = runs_[i].seeded ? ", seed " + std::to_string(runs_[i].seed) : "";
        std::snprintf(buf, sizeof buf, "%s %d/%d A_l %.1f %%%s: %s, eps1 %.3f%s%s", c_.seeds.empty() ? "level" : "run", int(i) + 1, levels, level,
                      seed.c_str(), stage.c_str(), eps1, rate, left);
        p.text = buf;
        cb_.report(p);
    }

private:
    const TriaxialStudyConfig& c_;
    const Callbacks& cb_;
    const std::vector<StudyRun>& runs_;
    std::vector<double> fraction_;
    std::chrono::steady_clock::time_point t0_;
    std::mutex mutex_;
};

/// Starts the study folder or checks the one to resume (study.json's settings must match), abrades
/// the fresh set once where no abrasion folder is reused, and returns the abraded shapes (.vdb,
/// one grid per level). Nothing is left of a study that fails here before it started.
std::vector<std::string> prepareStudy(const TriaxialStudyConfig& c, const std::string& dir, bool resume, const Callbacks& cb)
{
    std::error_code ec;
    checkOutputFolder(dir);
    const std::string settingsPath = dir + "/study.json";
    const bool started = fs::exists(settingsPath, ec);
    if (started && !resume) throw Error(dir + ": holds a study already (use --resume, or another folder)");
    if (!started && resume) throw Error(dir + ": no study to resume");
    std::vector<double> abraded;
    for (double l : c.levelsPct)
        if (l > 0) abraded.push_back(l);
    const std::string abrasionDir = c.abrasionDir.empty() ? dir + "/abrasion" : c.abrasionDir;
    const nlohmann::json settings = settingsJson(c, abrasionDir);
    if (started) {  // the study's own settings must match; each level's checkpoint checks its protocol
        nlohmann::json old;
        try {
            old = nlohmann::json::parse(std::ifstream(settingsPath));
        } catch (const std::exception&) {
            throw Error(settingsPath + ": not valid JSON");
        }
        if (!old.contains("seeds")) old["seeds"] = nlohmann::json::array();  // a study from before study.seeds
        for (const char* k : {"levels_pct", "seeds", "abrasion_folder", "firey"})
            if (old[k] != settings[k]) throw Error(c.triaxial.path + ": study." + k + " differs from the stopped study's (" + settingsPath + "): resume refused");
    }
    if (c.abrasionDir.empty() && abraded.empty())
        throw Error(c.triaxial.path + ": study.levels: give at least one level above 0 % (or reuse an abrasion folder)");
    std::vector<std::string> inputs;
    if (!c.abrasionDir.empty()) abradedShapes(c.abrasionDir, c.levelsPct);  // checked before anything is written
    else if (!started || !fs::exists(abrasionDir + "/abrasion.csv", ec)) inputs = freshShapes(c.triaxial);
    const bool madeDir = !fs::exists(dir, ec);
    try {
        if (!inputs.empty()) {  // abrade the fresh set once
            AbradeFilesOptions ao;
            ao.abrasion.levelsPct = abraded;
            ao.abrasion.flow = c.flow;
            ao.particle.resolution = c.triaxial.resolution;
            ao.particle.density = c.triaxial.density;
            ao.load.units = parseLengthUnit(c.triaxial.units);
            abradeFiles(inputs, abrasionDir, ao, cb);
        }
        if (!started) {
            fs::create_directories(dir);  // a reused abrasion folder: nothing has made it yet
            writeTextFile(settingsPath, settings.dump(1) + "\n");
        }
        writeTextFile(dir + "/effective_config.toml", effectiveStudyConfigToml(c));
    } catch (...) {
        if (madeDir) fs::remove_all(dir, ec);  // nothing of a study that never started
        throw;
    }
    return abradedShapes(abrasionDir, c.levelsPct);
}

/// One run of a level: resumed from its checkpoint where it has one, then its analysis.
void runStudyLevel(const TriaxialStudyConfig& c, const std::string& dir, const std::vector<StudyRun>& runs, std::size_t i,
                   const std::vector<std::string>& shapes, const Callbacks& cb, const std::function<bool()>& stop, StudyProgress& progress,
                   const std::function<std::shared_ptr<TriaxialEngine>()>& engine)
{
    const StudyRun& sr = runs[i];
    const double level = c.levelsPct[sr.level];
    const std::string runDir = dir + "/" + sr.name;
    TriaxialConfig tc = c.triaxial;
    tc.defaultedSections.clear();  // named once for the study
    tc.files = shapes;
    tc.fileScales = abradedScales(c.triaxial, shapes);
    if (!tc.fileScales.empty()) tc.shapeSet = dir + "/shape_set.csv";  // the abraded grids with their scales (runTriaxialStudy)
    tc.grid = levelName(level);
    tc.seed = sr.seed;
    std::error_code e;
    const bool hasCheckpoint = fs::exists(runDir + "/checkpoint.bin", e);
    if (!hasCheckpoint) fs::remove_all(runDir, e);  // a level stopped before its first checkpoint starts again
    if (sr.seeded) fs::create_directories(dir + "/" + levelName(level), e);
    Callbacks levelCb = cb.within(sr.name);
    levelCb.stop = stop;
    TriaxialSetup setup;
    if (engine) setup.engine = engine();
    TriaxialRun run(tc, runDir, hasCheckpoint, levelCb, setup);
    levelCb.progress = [&](const Progress&) {
        const TriaxialStatus& st = run.status();
        const double f = st.stage == TriaxialStage::Compression ? 0.1 * std::min(1.0, double(st.steps) / double(tc.maxCompressionSteps))
                                                                 : 0.1 + 0.9 * std::min(1.0, st.axialStrain / tc.axialStrain);
        progress.report(i, stageWord(st.stage == TriaxialStage::Done ? TriaxialStage::Shear : st.stage), st.axialStrain, f, st.stepsPerSecond);
    };
    try {
        run.run(levelCb);
    } catch (const Interrupted&) {
        throw Interrupted("interrupted in level " + sr.name + " at step " + std::to_string(run.status().steps) +
                          ": checkpoint written, resume continues the study");
    }
    progress.report(i, "analysis", tc.axialStrain, 1.0, 0.0);
    Callbacks analysisCb = cb.within(sr.name);
    analysisCb.stop = stop;
    analyzeRun(runDir, {}, analysisCb);
    cb.done(sr.name);
}

}  // namespace

TriaxialStudyResult runTriaxialStudy(const TriaxialStudyConfig& c, const std::string& dir, bool resume, const Callbacks& cb,
                                     const std::function<std::shared_ptr<TriaxialEngine>()>& engine)
{
    validateStudyLevels(c.levelsPct);
    checkStudyShear(c.triaxial);
    const std::vector<StudyRun> runs = studyRuns(c);
    StudyProgress progress(c, cb, runs);
    const std::vector<std::string> shapes = prepareStudy(c, dir, resume, cb);
    if (!c.triaxial.fileScales.empty()) {  // each level's run names its shapes as a set: the abraded grids, the stones' scales
        const std::vector<double> scales = abradedScales(c.triaxial, shapes);
        std::string text = "# the abraded shapes of " + c.triaxial.shapeSet + " with their scales (lsgrain study triaxial)\nfile,scale\n";
        char buf[40];
        for (std::size_t k = 0; k < shapes.size(); ++k) {
            std::snprintf(buf, sizeof buf, ",%.17g\n", scales[k]);
            text += shapes[k] + buf;
        }
        writeTextFile(dir + "/shape_set.csv", text);
    }
    if (!c.triaxial.defaultedSections.empty()) lsgrain::warn(cb.warn, defaultedSectionsLine(c.triaxial, dir + "/effective_config.toml"));
    auto runLevel = [&](std::size_t i, const std::function<bool()>& stop) { runStudyLevel(c, dir, runs, i, shapes, cb, stop, progress, engine); };
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (!levelFinished(dir + "/" + runs[i].name)) {
            pending.push_back(i);
        } else {
            progress.finished(i);
            cb.done(runs[i].name);
        }
    }
    int atOnce = std::min(c.levelsAtOnce, int(pending.size()));
    if (atOnce > 1 && engine) {
        if (cb.warn) cb.warn(c.triaxial.path + ": study.levels_at_once ignored: an external engine (LIGGGHTS) runs the levels in turn");
        atOnce = 1;
    }
    if (atOnce <= 1) {
        for (std::size_t i : pending) runLevel(i, cb.stop);
    } else {
        runLevelsSideBySide(pending, atOnce, cb.stop, runLevel);
    }
    TriaxialStudyResult result;
    result.dir = dir;
    std::vector<TableRow> runRows;
    for (std::size_t i = 0; i < c.levelsPct.size(); ++i) {
        const double level = c.levelsPct[i];
        const std::vector<double> scales = abradedScales(c.triaxial, shapes);
        const ShapeSetStats st = shapeSetStats(shapes, levelName(level), c.triaxial.density, scales);
        std::vector<TableRow> seedRows;
        for (const StudyRun& r : runs) {
            if (r.level != i) continue;
            TableRow row = levelRow(level, st, scales.empty() ? c.triaxial.scale : 1.0, dir + "/" + r.name);
            if (r.seeded) row.insert(row.begin() + 1, {"seed", double(r.seed)});
            seedRows.push_back(row);
        }
        result.rows.push_back(c.seeds.empty() ? seedRows[0] : seedMeanRow(seedRows));
        runRows.insert(runRows.end(), seedRows.begin(), seedRows.end());
    }
    result.runs = runRows;
    if (!c.seeds.empty()) {  // every run's own row beside the levels' means
        writeTextFile(dir + "/runs.csv", tableCsv(runRows));
        writeTextFile(dir + "/runs.json", tableJson(runRows));
    }
    writeTextFile(dir + "/levels.csv", tableCsv(result.rows));
    writeTextFile(dir + "/levels.json", tableJson(result.rows));
    return result;
}

}  // namespace lsgrain
