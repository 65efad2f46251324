// lsgrain export clumps INPUT... --out DIR: overlapping-sphere clumps of level sets for other DEM
// codes (clumps/export_clumps.h), with the errors achieved in DIR/clumps.csv.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/clumps/export_clumps.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace lsgrain::cli {
namespace {

std::vector<std::string> splitList(const std::string& text)
{
    std::vector<std::string> out;
    std::string cur;
    for (char c : text + ",") {
        if (c != ',') { cur += c; continue; }
        out.push_back(cur);
        cur.clear();
    }
    return out;
}

void refuseNonPositive(const CLI::Option* opt, double value)
{
    if (opt->count() > 0 && !(value > 0)) throw Error(opt->get_name() + " " + num(value) + ": must be positive");
}

void printClump(const ClumpExportRow& r)
{
    const ClumpFidelity& f = r.fidelity;
    std::fprintf(stderr, "lsgrain: %s: %zu spheres (%s), volume error %+.2f %%, inertia error %.2f %%, alpha_p %+.2f deg, surface error %.3g m, %.2f s\n",
                 r.name.c_str(), r.clump.spheres.size(), r.clump.stopRule.c_str(), 100 * f.volumeError, 100 * f.inertiaError,
                 f.alphaErrorDeg, f.surfaceError, r.seconds);
}

}  // namespace

void addExportCommand(CLI::App& app)
{
    auto* exp = app.add_subcommand("export", "level sets in other DEM codes' shape representations");
    exp->require_subcommand(1);
    auto* cmd = exp->add_subcommand("clumps", "overlapping-sphere clumps (LIGGGHTS multisphere, YADE, PFC, CSV) with their errors");
    struct Args {
        std::vector<std::string> inputs;
        std::string out, formats = "csv,liggghts,yade,pfc,vdb", frame = "body";
        ExportClumpsOptions o;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    ClumpOptions& c = args->o.clump;
    cmd->add_option("inputs", args->inputs, "meshes, particle .vdb files (every level-set grid) or lsgrain abrade folders")->required();
    cmd->add_option("--out,-o", args->out, "output folder")->required();
    cmd->add_option("--max-spheres", c.maxSpheres, "at most this many spheres per clump")->capture_default_str();
    auto* vol = cmd->add_option("--volume-error", c.volumeError, "stop at |V_clump/V - 1| <= this (0..1; default 0.02 when no error rule is given)");
    auto* ine = cmd->add_option("--inertia-error", c.inertiaError, "stop at max |I_i,clump/I_i - 1| <= this over the principal moments (0..1)");
    auto* sur = cmd->add_option("--surface-error", c.surfaceError, "stop when the grain's surface lies within this of the clump's, m");
    auto* rmin = cmd->add_option("--min-radius", c.minRadiusVoxels, "smallest sphere radius, voxels")->capture_default_str();
    cmd->add_option("--formats", args->formats, "comma-separated: csv, liggghts, yade, pfc, vdb")->capture_default_str();
    cmd->add_option("--frame", args->frame, "sphere coordinates: body (clump's centroid, principal axes) or grid (the input's)")
        ->check(CLI::IsMember({"body", "grid"}))->capture_default_str();
    args->particle.add(*cmd);
    cmd->callback([args, vol, ine, sur, rmin] {
        ClumpOptions& c = args->o.clump;
        refuseNonPositive(vol, c.volumeError);
        refuseNonPositive(ine, c.inertiaError);
        refuseNonPositive(sur, c.surfaceError);
        refuseNonPositive(rmin, c.minRadiusVoxels);
        if (vol->count() + ine->count() + sur->count() == 0) c.volumeError = 0.02;
        args->particle.validate();
        args->o.particle = args->particle.particle;
        args->o.load = args->particle.load();
        args->o.formats = splitList(args->formats);
        args->o.gridFrame = args->frame == "grid";
        ProgressLine progress("export", 0);
        const Callbacks cb = terminalCallbacks(progress);
        const auto t0 = std::chrono::steady_clock::now();
        const auto rows = exportClumps(args->inputs, args->out, args->o, cb);
        const double seconds = secondsSince(t0);
        std::vector<std::size_t> counts;
        for (const auto& r : rows) {
            printClump(r);
            counts.push_back(r.clump.spheres.size());
        }
        std::sort(counts.begin(), counts.end());
        std::fprintf(stderr, "lsgrain: wrote %zu clump(s) to %s in %.2f s (spheres per clump: min %zu, median %zu, max %zu); errors in %s/clumps.csv\n",
                     rows.size(), args->out.c_str(), seconds, counts.front(), counts[counts.size() / 2], counts.back(), args->out.c_str());
    });
}

}  // namespace lsgrain::cli
