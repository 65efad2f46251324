#include "lsgrain/bench/wall_compression.h"
#include "lsgrain/bench/process_memory.h"
#include "lsgrain/bench/stopwatch.h"

#include "lsgrain/dem/body_states.h"
#include "lsgrain/generate/superellipsoid.h"
#include "lsgrain/levelset/from_mesh.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace lsgrain {
namespace {

constexpr double kBenchD = 0.01;  // m, the superellipsoid's longest extent

/// dt: s; `so` returns the options used.
std::unique_ptr<Simulation> makeBenchSimulation(const std::shared_ptr<const Shape>& shape, const WallCompressionOptions& o, double dt,
                                                SimulationOptions& so, double localDamping = 0.2)
{
    LinearLawParams p;
    p.mode = o.mode;
    p.kn = p.ks = 4e6;
    p.knArea = p.ksArea = 4e6 * o.nodes / 3.0e-4;  // traction: the same stiffness spread over ~the surface area
    so.gravity = Eigen::Vector3d(0, 0, -9.81);
    so.friction = 0.5;
    so.localDamping = localDamping;
    so.dt = dt;
    so.initialOverlap = 0.2;
    so.nodeMargin = o.margin * kBenchD / 50;
    so.bothDirections = !o.oneDirection;
    return std::make_unique<Simulation>(std::vector<std::shared_ptr<const Shape>>{shape}, std::make_shared<LinearContactLaw>(p), so);
}

/// Six walls closing the box of side L0 about the origin, each moving inward at `speed`.
void addCompressingWalls(Simulation& sim, double L0, double speed)
{
    for (int a = 0; a < 3; ++a)
        for (const double s : {-1.0, 1.0}) {
            Wall w;
            w.normal = -s * Eigen::Vector3d::Unit(a);
            w.point = s * 0.5 * L0 * Eigen::Vector3d::Unit(a);
            w.velocity = speed * w.normal;
            w.friction = 0.5;
            sim.addWall(w);
        }
}

}  // namespace

WallCompression prepareWallCompression(const WallCompressionOptions& o)
{
    WallCompression w;
    w.state = std::filesystem::absolute(o.shared + "/bench/yade/states/state_N" + std::to_string(o.n) + "_se.csv").string();
    std::ifstream js(w.state + ".json");
    if (!js) throw Error(w.state + ".json: cannot read (is ../shared there? --shared DIR)");
    const nlohmann::json meta = nlohmann::json::parse(js);
    const double phi0 = meta.at("phi");
    w.L0 = meta.at("L");
    std::vector<Body> bodies = readBodyStates(w.state);
    if (int(bodies.size()) != o.n) throw Error(w.state + ": " + std::to_string(bodies.size()) + " bodies, expected " + std::to_string(o.n));

    const Stopwatch clock;
    const double rss0 = currentRssMb();
    const Mesh mesh = superellipsoidMesh(0.5 * kBenchD * Eigen::Vector3d(1, 0.8, 0.6), 0.5, 0.5, 400);
    const auto grid = levelSetFromMesh(mesh, kBenchD / 50, 3);
    w.shape = std::make_shared<const Shape>(Shape::fromLevelSet(*grid, {2650, o.nodes, 1}));
    w.shapeSeconds = clock.seconds(), w.rssAfterShapeMb = currentRssMb();
    w.shapeRssMb = w.rssAfterShapeMb - rss0;
    w.activeVoxels = std::size_t(grid->activeVoxelCount()), w.gridMb = double(grid->memUsage()) / 1e6;

    const Eigen::Quaterniond toGrid(w.shape->rotation());
    for (Body& b : bodies) {
        b.q = (b.q * toGrid).normalized();  // YADE's local frame is the grid's; ours is principal
        b.v.setZero();
    }
    w.yadeVolume = phi0 * w.L0 * w.L0 * w.L0 / o.n, w.Lend = std::cbrt(o.n * w.yadeVolume / 0.58);
    w.ruleDt = 0.2 * std::sqrt(w.shape->mass() / 4e6);
    w.dt = w.ruleDt;
    auto packing = [&](double dt, double damping, double wallSpeed) {  // the bodies as they are now, six walls
        SimulationOptions so;
        auto sim = makeBenchSimulation(w.shape, o, dt, so, damping);
        for (const Body& b : bodies) sim->addBody(b);
        addCompressingWalls(*sim, w.L0, wallSpeed);
        return sim;
    };
    if (o.mode != LinearLawParams::Mode::deepest) {
        // A spring per node: a contact's stiffness is k_n times its penetrating nodes, up to ~100x
        // one spring on YADE's packing (overlaps to 0.1 D). dt from the packing's own contacts: a
        // quarter of the stiffest body's stability limit (its stiffness may grow 16x during the
        // compression; with half, one body of the 100-particle packing outgrew 4x at step 1025).
        auto probe = packing(1e-6 * w.ruleDt, 0.2, 0);
        probe->computeForces();
        w.stableDt = probe->stableTimeStep();
        w.dt = std::min(w.ruleDt, 0.25 * w.stableDt);
        auto relax = packing(w.dt, 0.9, 0);
        for (int k = 0; k < o.relaxSteps; ++k) relax->step();
        for (std::size_t i = 0; i < bodies.size(); ++i) bodies[i] = relax->body(int(i)), bodies[i].v.setZero(), bodies[i].w.setZero();
    }
    // The deepest law's wall speed for every law; a law with a smaller dt takes more steps.
    w.wallSpeed = (w.L0 - w.Lend) / 2 / (o.steps * w.ruleDt);
    w.steps = long(std::ceil(o.steps * (w.ruleDt / w.dt) - 1e-9));  // the whole compression, 0.50 -> 0.58
    w.sim = packing(w.dt, 0.2, w.wallSpeed);
    return w;
}

WallCompressionRun runWallCompression(WallCompression& w, const WallCompressionOptions& o)
{
    Simulation& sim = *w.sim;
    sim.computeForces();
    WallCompressionRun r;
    double samples = 0, builds = 0;
    const Stopwatch clock;
    for (long k = 0; k < w.steps; ++k) sim.step(), samples += double(sim.nodeSamples()), builds += double(sim.nodeListBuilds());
    r.seconds = clock.seconds();
    r.samplesPerStep = samples / double(w.steps), r.buildsPerStep = builds / double(w.steps), r.pairChecks = sim.pairChecks();
    double ov = 0, ovMax = 0;
    for (const auto& c : sim.contacts()) {
        (!c.withWall() ? r.contactsPP : r.contactsPW) += 1;
        if (!c.withWall() && (c.nodesA == 0 || c.nodesA == c.nodes)) ++r.oneSided;
        if (!c.withWall() && c.overlap < 5e-4 * kBenchD) ++r.shallow;
        ov += c.overlap, ovMax = std::max(ovMax, c.overlap);
    }
    const int contacts = r.contactsPP + r.contactsPW;
    r.meanOverlapOverD = contacts ? ov / contacts / kBenchD : 0.0, r.maxOverlapOverD = ovMax / kBenchD;
    r.particleStepsPerS = double(o.n) * double(w.steps) / r.seconds;
    r.stateKbPerBody = double(sim.memoryBytes()) / o.n / 1024;
    r.rssBodiesMb = currentRssMb() - w.rssAfterShapeMb, r.peakRssMb = peakRssMb();
    return r;
}

bool yadeAvailable()
{
    return std::system("command -v yade >/dev/null 2>&1") == 0;
}

YadeWallCompression runYadeWallCompression(const WallCompressionOptions& o, const std::string& state, const WarningSink& warnings)
{
    const auto tmp = std::filesystem::temp_directory_path() / ("lsgrain-bench-dem-" + std::to_string(::getpid()));
    std::filesystem::create_directories(tmp);
    const std::string script = std::filesystem::absolute(o.shared + "/bench/yade/yade_lsdem_bench.py").string();
    const std::string cmd = "cd '" + tmp.string() + "' && STATE='" + state + "' N=" + std::to_string(o.n) +
                            " NODES=2000 STEPS=" + std::to_string(o.steps) + " PHI_B=0.58 OUTDIR='" + tmp.string() + "' yade -j" +
                            std::to_string(o.threads) + " -n -x '" + script + "' > yade.log 2>&1";
    if (std::system(cmd.c_str()) != 0) warn(warnings, "yade failed, see " + tmp.string() + "/yade.log");
    nlohmann::json y;
    std::ifstream log(tmp / "yade.log");
    for (std::string line; std::getline(log, line);)
        if (line.rfind("RESULT ", 0) == 0) {
            y = nlohmann::json::parse(line.substr(7));
            break;
        }
    if (y.is_null()) throw Error("bench dem: no RESULT line from yade (see " + (tmp / "yade.log").string() + ")");
    YadeWallCompression r;
    r.msPerStep = y.at("ms_per_step"), r.particleStepsPerS = y.at("particle_steps_per_s");
    r.contactsPP = y.at("contacts_pp_final"), r.contactsPW = y.at("contacts_pw_final");
    r.meanOverlapOverD = y.at("meanOverlap_over_D"), r.maxOverlapOverD = y.at("maxOverlap_over_D"), r.peakRssMb = y.at("peak_rss_MB");
    std::filesystem::remove_all(tmp);
    return r;
}

}  // namespace lsgrain
