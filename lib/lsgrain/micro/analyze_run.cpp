#include "lsgrain/micro/analyze_run.h"

#include "lsgrain/error.h"
#include "lsgrain/triaxial_stage.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vtp_file.h"
#include "lsgrain/micro/force_chains.h"
#include "lsgrain/micro/micro_measures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace lsgrain {
namespace {

constexpr int kCosBins = 9, kAzimuthBins = 12;

/// Contact-normal density on equal-area bins of the upper hemisphere (1 = isotropic).
std::string normalRows(const ContactSnapshot& s)
{
    std::vector<int> count(kCosBins * kAzimuthBins, 0);
    int n = 0;
    for (const ContactSample& c : s.contacts) {
        if (c.withWall()) continue;
        const Eigen::Vector3d v = c.normal.z() < 0 ? Eigen::Vector3d(-c.normal) : c.normal;
        const int i = std::min(int(v.z() * kCosBins), kCosBins - 1);
        double az = std::atan2(v.y(), v.x());
        if (az < 0) az += 2 * M_PI;
        const int j = std::min(int(az / (2 * M_PI) * kAzimuthBins), kAzimuthBins - 1);
        ++count[std::size_t(i * kAzimuthBins + j)], ++n;
    }
    std::string rows;
    char line[160];
    for (int i = 0; i < kCosBins; ++i)
        for (int j = 0; j < kAzimuthBins; ++j) {
            const double d = n > 0 ? double(count[std::size_t(i * kAzimuthBins + j)]) * kCosBins * kAzimuthBins / n : 0;
            std::snprintf(line, sizeof line, "%ld,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", s.step, s.stage, s.eps1, double(i) / kCosBins, double(i + 1) / kCosBins,
                          360.0 * j / kAzimuthBins, 360.0 * (j + 1) / kAzimuthBins, d);
            rows += line;
        }
    return rows;
}

}  // namespace

AnalyzeResult analyzeRun(const std::string& runDir, const AnalyzeOptions& o, const Callbacks& cb)
{
    if (!(o.critStrain >= 0 && o.critStrain < 1)) throw Error("analyze: the critical-state strain must lie in [0, 1)");
    const fs::path dir = fs::path(runDir) / "contacts";
    if (!fs::is_directory(dir)) throw Error(runDir + ": no contacts/ folder (not a triaxial run folder, or written before contact snapshots existed)");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".bin" && e.path().stem().string().rfind("contacts_", 0) == 0) files.push_back(e.path());
    if (files.empty()) throw Error(dir.string() + ": no contact snapshots (contacts_STEP.bin)");
    std::sort(files.begin(), files.end());
    AnalyzeResult r;
    r.out = o.out.empty() ? (fs::path(runDir) / "analysis").string() : o.out;
    StagingFolder staging(r.out);
    const fs::path stage(staging.path());
    std::string csv = microCsvHeader(), normals = "step,stage,eps1,cos_theta_from,cos_theta_to,azimuth_from_deg,azimuth_to_deg,density\n";
    std::map<std::string, double> crit;
    std::vector<std::string> order;
    std::vector<std::pair<double, std::string>> pvd;
    for (std::size_t k = 0; k < files.size(); ++k) {
        cb.checkStop("during the analysis of " + runDir + ": nothing written");
        const ContactSnapshot s = readContactSnapshot(files[k].string());
        const MicroMeasures m = microMeasures(s);
        csv += microCsvRow(s, m);
        normals += normalRows(s);
        if (s.stage == stageNumber(TriaxialStage::Shear) && s.eps1 >= o.critStrain) {
            for (const auto& [name, v] : microColumns(s, m)) {
                if (!crit.count(name)) order.push_back(name);
                crit[name] += v;
            }
            ++r.critical;
        }
        if (o.vtk) {
            const std::string name = "force_chains_" + files[k].stem().string().substr(9) + ".vtp";
            writeForceChains(s, (stage / name).string());
            pvd.emplace_back(s.time, name);
        }
        ++r.snapshots;
        cb.report({"analysis", "", double(k + 1), double(files.size()), "snapshots", -1, ""});
    }
    nlohmann::json j;
    j["run"] = runDir;
    j["snapshots"] = r.snapshots;
    j["critical_state"]["definition"] = "mean over the contact snapshots in shear with eps1 >= " + std::to_string(o.critStrain);
    j["critical_state"]["snapshots"] = r.critical;
    for (const std::string& name : order)
        if (name != "time_s" && name != "step" && name != "stage") j["critical_state"][name] = crit[name] / r.critical;
    writeTextFile((stage / "micro_snapshots.csv").string(), csv);
    writeTextFile((stage / "normals.csv").string(), normals);
    writeTextFile((stage / "summary.json").string(), j.dump(2) + "\n");
    if (o.vtk) writePvd((stage / "force_chains.pvd").string(), pvd);
    staging.commitReplacing();  // the previous analysis goes as a whole
    return r;
}

}  // namespace lsgrain
