// lsgrain bench dem: LS-DEM step cost on the dense superellipsoid packings of
// ../shared/bench/yade/states, with YADE's own LS-DEM run on the same packing and protocol in the
// same invocation when `yade` is installed (its stage B: particles at rest, gravity, six walls
// moving in at constant speed so that the solid fraction goes 0.50 -> 0.58 over the run,
// kn = ks = 4e6 N/m, mu = 0.5, local damping 0.2, dt = 0.2 sqrt(m/kn)). Our contact law is the
// linear one on the deepest node (`deepest`), the analogue of YADE's ScGeom + CundallStrack.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/dem/body_states.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"
#include "lsgrain/generate/superellipsoid.h"
#include "lsgrain/levelset/from_mesh.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

namespace lsgrain::cli {
namespace {

double peakRssMb()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

double currentRssMb()
{
    std::ifstream f("/proc/self/status");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0;
}

struct Options {
    int n = 100, steps = 300, threads = 1, nodes = 2000;
    double margin = 1;
    std::string shared = "../shared", mode = "deepest";
    bool yade = true, oneDirection = false;
};

/// YADE's RESULT line as JSON, or null when it failed.
nlohmann::json runYade(const Options& o, const std::string& state, const std::filesystem::path& tmp)
{
    const std::string script = std::filesystem::absolute(o.shared + "/bench/yade/yade_lsdem_bench.py").string();
    const std::string cmd = "cd '" + tmp.string() + "' && STATE='" + state + "' N=" + std::to_string(o.n) +
                            " NODES=2000 STEPS=" + std::to_string(o.steps) + " PHI_B=0.58 OUTDIR='" + tmp.string() + "' yade -j" +
                            std::to_string(o.threads) + " -n -x '" + script + "' > yade.log 2>&1";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "lsgrain: warning: yade failed, see %s/yade.log\n", tmp.c_str());
    std::ifstream log(tmp / "yade.log");
    for (std::string line; std::getline(log, line);)
        if (line.rfind("RESULT ", 0) == 0) return nlohmann::json::parse(line.substr(7));
    return nullptr;
}

void benchDem(const Options& o)
{
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads));
    const std::string state = std::filesystem::absolute(o.shared + "/bench/yade/states/state_N" + std::to_string(o.n) + "_se.csv").string();
    std::ifstream js(state + ".json");
    if (!js) throw Error(state + ".json: cannot read (is ../shared there? --shared DIR)");
    const nlohmann::json meta = nlohmann::json::parse(js);
    const double L0 = meta.at("L"), phi0 = meta.at("phi"), D = 0.01;
    std::vector<Body> bodies = readBodyStates(state);
    if (int(bodies.size()) != o.n) throw Error(state + ": " + std::to_string(bodies.size()) + " bodies, expected " + std::to_string(o.n));

    // The shape: YADE's superellipsoid (half-extents D/2 (1, 0.8, 0.6), epsilons 0.5), grid D/50.
    auto t0 = std::chrono::steady_clock::now();
    const double rss0 = currentRssMb();
    const Mesh mesh = superellipsoidMesh(0.5 * D * Eigen::Vector3d(1, 0.8, 0.6), 0.5, 0.5, 400);
    const auto grid = levelSetFromMesh(mesh, D / 50, 3);
    auto shape = std::make_shared<const Shape>(Shape::fromLevelSet(*grid, {2650, o.nodes, 1}));
    const double tShape = secondsSince(t0), rssShape = currentRssMb();
    LinearLawParams p;
    p.mode = o.mode == "node" ? LinearLawParams::Mode::node : o.mode == "traction" ? LinearLawParams::Mode::traction
                                                                                    : LinearLawParams::Mode::deepest;
    p.kn = p.ks = 4e6;
    p.knArea = p.ksArea = 4e6 * o.nodes / 3.0e-4;  // traction: the same stiffness spread over ~the surface area
    SimulationOptions so;
    so.gravity = Eigen::Vector3d(0, 0, -9.81);
    so.friction = 0.5;
    so.localDamping = 0.2;
    so.dt = 0.2 * std::sqrt(shape->mass() / 4e6);
    so.initialOverlap = 0.2;
    so.nodeMargin = o.margin * D / 50;
    so.bothDirections = !o.oneDirection;
    Simulation sim({shape}, std::make_shared<LinearContactLaw>(p), so);
    const Eigen::Quaterniond toGrid(shape->rotation());
    for (Body& b : bodies) {
        b.q = (b.q * toGrid).normalized();  // YADE's local frame is the grid's; ours is principal
        b.v.setZero();
        sim.addBody(b);
    }
    const double Vp = phi0 * L0 * L0 * L0 / o.n, Lend = std::cbrt(o.n * Vp / 0.58);
    const double vWall = (L0 - Lend) / 2 / (o.steps * so.dt);
    for (int a = 0; a < 3; ++a)
        for (const double s : {-1.0, 1.0}) {
            Wall w;
            w.normal = -s * Eigen::Vector3d::Unit(a);
            w.point = s * 0.5 * L0 * Eigen::Vector3d::Unit(a);
            w.velocity = vWall * w.normal;
            w.friction = 0.5;
            sim.addWall(w);
        }
    std::printf("shape: V %.4e m^3 (YADE %.4e), m %.4e kg, %zu nodes, %zu active voxels (%.2f MB), built in %.2f s; dt %.4e s, "
                "wall speed %.3f m/s, L %.5f -> %.5f m\n",
                shape->volume(), Vp, shape->mass(), shape->nodes().size(), std::size_t(grid->activeVoxelCount()),
                double(grid->memUsage()) / 1e6, tShape, so.dt, vWall, L0, Lend);
    sim.computeForces();
    double samples = 0, builds = 0;
    t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < o.steps; ++k) sim.step(), samples += double(sim.nodeSamples()), builds += double(sim.nodeListBuilds());
    const double tRun = secondsSince(t0);
    int pp = 0, pw = 0, oneSided = 0, shallow = 0;
    double ov = 0, ovMax = 0;
    for (const auto& c : sim.contacts()) {
        (!c.withWall() ? pp : pw) += 1;
        if (!c.withWall() && (c.nodesA == 0 || c.nodesA == c.nodes)) ++oneSided;
        if (!c.withWall() && c.overlap < 5e-4 * D) ++shallow;
        ov += c.overlap, ovMax = std::max(ovMax, c.overlap);
    }
    const double ours = o.n * o.steps / tRun, perBodyKb = double(sim.memoryBytes()) / o.n / 1024;
    if (!o.oneDirection)  // with one direction every contact is one-sided by construction
        std::printf("lsgrain: of the %d p-p contacts %d are seen from one body's nodes only (YADE tests one direction), %d overlap "
                "less than 5e-4 D\n",
                pp, oneSided, shallow);
    std::printf("lsgrain (%s law, %s, %d thread%s): %.3f ms/step, %.0f particle-steps/s, %.0f node samples/step, %.1f node-list builds/step, pairs checked %ld, "
                "contacts p-p %d / p-w %d, overlap/D mean %.2e max %.2e, engine state %.1f KB/body, RSS: shape %.1f MB, "
                "bodies+contacts %.1f MB (%.1f KB/body), peak %.0f MB\n",
                o.mode.c_str(), o.oneDirection ? "one direction" : "both directions", o.threads, o.threads > 1 ? "s" : "", 1e3 * tRun / o.steps, ours, samples / o.steps, builds / o.steps, sim.pairChecks(), pp, pw,
                pp + pw ? ov / (pp + pw) / D : 0.0, ovMax / D, perBodyKb, rssShape - rss0, currentRssMb() - rssShape,
                (currentRssMb() - rssShape) * 1024 / o.n, peakRssMb());
    const bool haveYade = o.yade && std::system("command -v yade >/dev/null 2>&1") == 0;
    if (!haveYade) {
        std::printf("RESULT bench dem N=%d threads=%d ours %.0f particle-steps/s; yade %s\n", o.n, o.threads, ours,
                    o.yade ? "absent (apt-get install yade)" : "skipped");
        return;
    }
    const auto tmp = std::filesystem::temp_directory_path() / ("lsgrain-bench-dem-" + std::to_string(::getpid()));
    std::filesystem::create_directories(tmp);
    const nlohmann::json y = runYade(o, state, tmp);
    if (y.is_null()) throw Error("bench dem: no RESULT line from yade (see " + (tmp / "yade.log").string() + ")");
    const double theirs = y.at("particle_steps_per_s");
    std::printf("YADE LS-DEM (-j%d): %.3f ms/step, %.0f particle-steps/s, contacts p-p %d / p-w %d, overlap/D mean %.2e max %.2e, "
                "peak RSS %.0f MB\n",
                o.threads, double(y.at("ms_per_step")), theirs, int(y.at("contacts_pp_final")), int(y.at("contacts_pw_final")),
                double(y.at("meanOverlap_over_D")), double(y.at("maxOverlap_over_D")), double(y.at("peak_rss_MB")));
    std::printf("RESULT bench dem N=%d threads=%d %s ours/YADE particle-steps/s = %.1fx (target >= 20x per core); %.1f KB per body "
                "(target <= 36 KB)\n",
                o.n, o.threads, o.oneDirection ? "one-direction" : "both-directions", ours / theirs, perBodyKb);
    std::filesystem::remove_all(tmp);
}

}  // namespace

void addDemBench(CLI::App& bench)
{
    auto o = std::make_shared<Options>();
    auto* cmd = bench.add_subcommand("dem", "LS-DEM step cost on the YADE benchmark packings vs YADE's LS-DEM (when installed)");
    cmd->add_option("--n", o->n, "packing: 100, 500 or 1000 particles")->check(CLI::IsMember({100, 500, 1000}));
    cmd->add_option("--steps", o->steps, "steps (the wall compression spans them)")->check(CLI::Range(10, 100000));
    cmd->add_option("--threads", o->threads, "threads, for us and for yade -j")->check(CLI::Range(1, 256));
    cmd->add_option("--shared", o->shared, "the shared folder holding bench/yade");
    cmd->add_option("--law", o->mode, "contact law mode: deepest (as YADE), node or traction")
        ->check(CLI::IsMember({"deepest", "node", "traction"}));
    cmd->add_option("--nodes", o->nodes, "surface nodes per shape (YADE runs with 2000)")->check(CLI::Range(10, 1000000));
    cmd->add_option("--margin", o->margin, "node-list margin, voxels")->check(CLI::Range(0.05, 10.0));
    cmd->add_flag("!--no-yade", o->yade, "skip the YADE run");
    cmd->add_flag("--one-direction", o->oneDirection, "test one body's nodes per pair (YADE's rule) instead of both ways");
    cmd->callback([o] { benchDem(*o); });
}

}  // namespace lsgrain::cli
