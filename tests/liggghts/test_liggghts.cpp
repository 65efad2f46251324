// LIGGGHTS with pair lsgrain and fix lsgrain/nve against our engine, run
// under mpirun with 1, 2 and 4 ranks (tests/CMakeLists.txt):
//   test_liggghts pair DIR ASSETS        two bodies in a fixed pose (each on its own rank when
//                                        there are two): force and torque equal our engine's within
//                                        1e-12 relative for the node, traction and deepest laws,
//                                        then 50 steps with damping and friction; a body against a
//                                        moving plane (fix lsgrain/walls) likewise; a free body
//                                        spun about its intermediate axis (flips, |L|, energy)
//   test_liggghts packing DIR ASSETS OUT 200 bodies, 500 steps from the same state, same law, dt
//                                        and integrator: positions and orientations within 1e-9;
//                                        linear and angular momentum conserved; the state to OUT
//   test_liggghts agree OUT...           the runs' states agree within 1e-9
//   test_liggghts settings               pair_style lsgrain's arguments read back bit for bit
// Prints every measured number; exit 0 = pass.
#include "liggghts_session.h"

#include "lsgrain/liggghts/fix_lsgrain_walls.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "lammps.h"
#include "modify.h"

#include "lsgrain/dem/pair_contact.h"
#include "lsgrain/dem/shape_library.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace lsgrain;
using lsgrain::test::BodyState;
using lsgrain::test::LiggghtsSession;

namespace {

int rank = 0, failures = 0;

void check(bool ok, const std::string& what)
{
    if (rank == 0) std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

std::string fmt(double x)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.3g", x);
    return b;
}

// Three bundled ballast shapes as VDB files and a library file (rank 0 writes, all read).
std::vector<std::shared_ptr<const Shape>> makeShapes(const std::string& dir, const std::string& assets, double density, int nodes)
{
    std::vector<std::string> files;
    for (int k = 0; k < 3; ++k) files.push_back(dir + "/shape_" + std::to_string(k) + ".vdb");
    if (rank == 0) {
        std::ofstream lib(dir + "/shapes.txt");
        for (int k = 0; k < 3; ++k) {
            ParticleOptions po;
            po.resolution = 20;
            auto g = makeParticle(loadMesh(assets + "/particles/ballast_00" + std::to_string(k) + ".stl"), po);
            writeVdb(files[std::size_t(k)], {g});
            lib << "shape_" << k << ".vdb\n";
        }
    }
    MPI_Barrier(MPI_COMM_WORLD);
    ShapeLibraryOptions o;
    o.density = density, o.nodes = nodes;
    return loadShapeLibrary(files, o);
}

std::string pairStyle(const std::string& dir, const LinearLawParams& p, double density, int nodes, double friction, double margin)
{
    const char* modes[] = {"node", "traction", "deepest"};
    char b[600];
    std::snprintf(b, sizeof b,
                  "pair_style lsgrain library %s/shapes.txt density %.17g nodes %d law %s kn %.17g ks %.17g kn_area %.17g ks_area %.17g "
                  "damping_ratio %.17g friction %.17g margin %.17g",
                  dir.c_str(), density, nodes, modes[int(p.mode)], p.kn, p.ks, p.knArea, p.ksArea, p.dampingRatio, friction, margin);
    return b;
}

double relDiff(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double scale) { return (a - b).norm() / scale; }

Eigen::Quaterniond randomRotation(std::mt19937& g)
{
    std::normal_distribution<double> n;
    Eigen::Quaterniond q(n(g), n(g), n(g), n(g));
    return q.normalized();
}

// --- pair -------------------------------------------------------------------------------------
void pairTest(const std::string& dir, const std::string& assets)
{
    const double density = 2700;
    const int nodes = 2000;
    auto shapes = makeShapes(dir, assets, density, nodes);
    std::mt19937 gen(7);
    Body A, B;
    A.shape = 0, B.shape = 1;
    A.q = randomRotation(gen), B.q = randomRotation(gen);
    A.v = {0.05, -0.02, 0.005}, B.v = {-0.05, 0.01, 0.0}, A.w = {1.0, 0.5, -2.0}, B.w = {-0.7, 0.2, 0.9};
    const Shape &sa = *shapes[0], &sb = *shapes[1];
    const double rmin = std::min(sa.boundingRadius(), sb.boundingRadius());
    const double margin = std::min(sa.voxelSize(), sb.voxelSize());
    // Bisect the centre distance to a deepest overlap of ~2 % of the smaller bounding radius.
    LinearContactLaw probe(LinearLawParams{LinearLawParams::Mode::deepest, 1e6, 1e6, 0, 0, 0, 0, false});
    double lo = 0, hi = sa.boundingRadius() + sb.boundingRadius();
    for (int it = 0; it < 60; ++it) {
        const double s = 0.5 * (lo + hi);
        A.x = {-0.5 * s, 0, 0}, B.x = {0.5 * s, 0, 0};
        NodeCache c;
        ContactHistory h;
        const auto e = evaluateBodyPair(sa, A, {A.q.toRotationMatrix(), A.x}, sb, B, {B.q.toRotationMatrix(), B.x}, probe, {margin, true, 0}, 0, c, h);
        (e.geometry.depth > 0.02 * rmin ? lo : hi) = s;
    }
    A.x = {-0.5 * hi, 0, 0}, B.x = {0.5 * hi, 0, 0};
    const char* names[] = {"node", "traction", "deepest"};
    for (int mode = 0; mode < 3; ++mode) {
        LinearLawParams p;
        p.mode = LinearLawParams::Mode(mode);
        p.kn = p.ks = mode == 0 ? 2e4 : 4e6;  // N/m per node (node) or per contact (deepest)
        p.knArea = p.ksArea = 4e6 / (M_PI * rmin * rmin * 0.02);
        p.dampingRatio = 0.2;
        SimulationOptions so;
        so.friction = 0.5, so.localDamping = 0.3, so.nodeMargin = margin, so.initialOverlap = 0.2, so.timeStepFactor = 0.05;
        Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), so);
        sim.addBody(A), sim.addBody(B);
        sim.computeForces();
        const double dt = sim.dt();
        int ranks = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &ranks);
        // Two ranks: one body each, the pair crosses the boundary.
        LiggghtsSession lig(0.2, 3, dir + "/log." + names[mode], ranks == 2 ? "2 1 1" : "* * *");
        lig.addBodies({A, B}, shapes);
        lig.command("neighbor " + std::to_string(0.2 * rmin) + " bin");
        lig.command("neigh_modify delay 0");
        lig.command(pairStyle(dir, p, density, nodes, 0.5, margin));
        lig.command("pair_coeff * *");
        char ts[80];
        std::snprintf(ts, sizeof ts, "timestep %.17g", dt);
        lig.command(ts);
        lig.command("fix integrate all lsgrain/nve local_damping 0.3");
        lig.command("run 0");
        auto st = lig.state();
        const double fs = sim.force(0).norm(), ts0 = std::max(sim.torque(0).norm(), sim.torque(1).norm());
        double worst = 0;
        for (int k = 0; k < 2; ++k)
            worst = std::max({worst, relDiff(st[std::size_t(k)].force, sim.force(k), fs), relDiff(st[std::size_t(k)].torque, sim.torque(k), ts0)});
        check(fs > 0 && sim.contacts().size() == 1 && sim.contacts()[0].nodes > (mode == 2 ? 0 : 3),
              std::string(names[mode]) + ": the pose is a contact (" + std::to_string(sim.contacts()[0].nodes) + " nodes, |F| " + fmt(fs) + " N)");
        // Both hosts call the same evaluateBodyPair on the same bits: equal to round-off of the sums.
        check(worst <= 1e-12, std::string(names[mode]) + ": fixed pose, force and torque on both bodies, max relative difference " + fmt(worst) + " <= 1e-12");
        // 50 steps with the tangential spring, friction, dashpot and local damping.
        int touchingSteps = 0;
        for (int k = 0; k < 50; ++k) sim.step(), touchingSteps += sim.contacts().empty() ? 0 : 1;
        lig.command("run 50");
        st = lig.state();
        double dx = 0, dq = 0, df = 0;
        for (int k = 0; k < 2; ++k) {
            const Body& b = sim.bodies()[std::size_t(k)];
            dx = std::max(dx, (st[std::size_t(k)].body.x - b.x).norm() / rmin);
            dq = std::max(dq, (st[std::size_t(k)].body.q.coeffs() - b.q.coeffs()).norm());
            df = std::max(df, relDiff(st[std::size_t(k)].force, sim.force(k), std::max(sim.force(0).norm(), 1e-30)));
        }
        check(dx <= 1e-12 && dq <= 1e-12 && df <= 1e-12, std::string(names[mode]) + ": after 50 steps |dx|/r " + fmt(dx) + ", |dq| " + fmt(dq) +
                                                            ", force " + fmt(df) + " (all <= 1e-12; touching in " +
                                                            std::to_string(touchingSteps) + " of 50 steps)");
    }
}

// --- wall ---------------------------------------------------------------------------------------
// One body on a plane (fix lsgrain/walls) in a fixed pose, then 50 steps with the plane moving up.
void wallTest(const std::string& dir, const std::string& assets)
{
    const double density = 2700;
    const int nodes = 2000;
    auto shapes = makeShapes(dir, assets, density, nodes);
    const Shape& sa = *shapes[2];
    const double r = sa.boundingRadius(), margin = sa.voxelSize();
    std::mt19937 gen(5);
    Body A;
    A.shape = 2, A.q = randomRotation(gen), A.v = {0.02, -0.01, -0.03}, A.w = {0.5, -1.0, 0.3};
    Wall W;
    W.point = {0.01, -0.02, -0.05}, W.normal = Eigen::Vector3d(0.1, -0.2, 1.0).normalized(), W.velocity = 0.01 * W.normal, W.friction = 0.4;
    LinearContactLaw probe(LinearLawParams{LinearLawParams::Mode::deepest, 1e6, 1e6, 0, 0, 0, 0, false});
    double lo = 0, hi = r;  // height of the centroid above the plane: deepest node ~2 % of r
    for (int it = 0; it < 60; ++it) {
        const double z = 0.5 * (lo + hi);
        A.x = W.point + z * W.normal;
        NodeCache c;
        ContactHistory h;
        const auto e = evaluateBodyWall(sa, A, {A.q.toRotationMatrix(), A.x}, W, probe, margin, 0, c, h);
        (e.geometry.depth > 0.02 * r ? lo : hi) = z;
    }
    A.x = W.point + hi * W.normal;
    const char* names[] = {"node", "traction", "deepest"};
    for (int mode = 0; mode < 3; ++mode) {
        LinearLawParams p;
        p.mode = LinearLawParams::Mode(mode);
        p.kn = p.ks = mode == 0 ? 2e4 : 4e6;
        p.knArea = p.ksArea = 4e6 / (M_PI * r * r * 0.02);
        p.dampingRatio = 0.2;
        SimulationOptions so;
        so.localDamping = 0.3, so.nodeMargin = margin, so.initialOverlap = 0.2, so.timeStepFactor = 0.05;
        Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), so);
        sim.addBody(A);
        sim.addWall(W);
        sim.computeForces();
        LiggghtsSession lig(0.3, 3, dir + "/log.wall_" + names[mode]);
        lig.addBodies({A}, shapes);
        lig.command("neighbor " + std::to_string(0.2 * r) + " bin");
        lig.command(pairStyle(dir, p, density, nodes, 0.5, margin));
        lig.command("pair_coeff * *");
        char c[400];
        std::snprintf(c, sizeof c, "timestep %.17g", sim.dt());
        lig.command(c);
        lig.command("fix integrate all lsgrain/nve local_damping 0.3");
        std::snprintf(c, sizeof c, "fix walls all lsgrain/walls plane %.17g %.17g %.17g %.17g %.17g %.17g velocity %.17g %.17g %.17g friction 0.4",
                      W.point[0], W.point[1], W.point[2], W.normal[0], W.normal[1], W.normal[2], W.velocity[0], W.velocity[1], W.velocity[2]);
        lig.command(c);
        lig.command("run 0");
        auto* fix = dynamic_cast<FixLsgrainWalls*>(lig.lammps()->modify->fix[lig.lammps()->modify->find_fix("walls")]);
        auto st = lig.state();
        const double fs = sim.force(0).norm();
        double worst = std::max({relDiff(st[0].force, sim.force(0), fs), relDiff(st[0].torque, sim.torque(0), sim.torque(0).norm()),
                                 relDiff(fix->walls()[0].force, sim.walls()[0].force, fs)});
        check(sim.contacts().size() == 1 && sim.contacts()[0].nodes > (mode == 2 ? 0 : 3),
              std::string(names[mode]) + ": body on a wall, " + std::to_string(sim.contacts()[0].nodes) + " nodes, |F| " + fmt(fs) + " N");
        check(worst <= 1e-12, std::string(names[mode]) + ": body on a wall, force, torque and wall force, max relative difference " + fmt(worst) + " <= 1e-12");
        int touching = 0;
        for (int k = 0; k < 50; ++k) sim.step(), touching += sim.contacts().empty() ? 0 : 1;
        lig.command("run 50");
        st = lig.state();
        const double dx = (st[0].body.x - sim.bodies()[0].x).norm() / r, dq = (st[0].body.q.coeffs() - sim.bodies()[0].q.coeffs()).norm();
        const double dw = (fix->walls()[0].point - sim.walls()[0].point).norm() / r;
        check(dx <= 1e-12 && dq <= 1e-12 && dw <= 1e-12, std::string(names[mode]) + ": body on a moving wall after 50 steps |dx|/r " + fmt(dx) +
                                                             ", |dq| " + fmt(dq) + ", wall |dx|/r " + fmt(dw) + " (<= 1e-12; touching in " +
                                                             std::to_string(touching) + " of 50 steps)");
    }
}

// --- free rotation --------------------------------------------------------------------------------
// One ballast body spun about its intermediate principal axis (Dzhanibekov): fix lsgrain/nve
// against our engine's integrator, the flips, and the kinetic energy and |L| it keeps.
void rotationTest(const std::string& dir, const std::string& assets)
{
    const double density = 2700;
    const int nodes = 500;
    auto shapes = makeShapes(dir, assets, density, nodes);
    const Shape& s = *shapes[0];
    const Eigen::Vector3d I = s.principalInertia();
    Body A;
    A.shape = 0;
    A.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
    A.w = A.q * Eigen::Vector3d(0.5, 20.0, 0.5);  // rad/s, body axes: about the intermediate one
    SimulationOptions so;
    so.dt = 5e-5;  // s: below the stability limit of one kn = 4e6 N/m contact (unused here)
    LinearLawParams p;
    p.mode = LinearLawParams::Mode::deepest, p.kn = p.ks = 4e6;
    Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), so);
    sim.addBody(A);
    const double e0 = sim.kineticEnergy(), l0 = angularMomentum(A, I).norm();
    const Eigen::Vector3d L = angularMomentum(A, I).normalized();
    int flips = 0;
    double sign = 1;
    for (int k = 0; k < 100000; ++k) {
        sim.step();
        const double c = (sim.bodies()[0].q * Eigen::Vector3d::UnitY()).dot(L);
        if (c * sign < -0.9) ++flips, sign = -sign;
    }
    LiggghtsSession lig(0.3, 3, dir + "/log.rotation");
    lig.addBodies({A}, shapes);
    lig.command(pairStyle(dir, p, density, nodes, 0, s.voxelSize()));
    lig.command("pair_coeff * *");
    lig.command("timestep 5e-5");
    lig.command("fix integrate all lsgrain/nve");
    lig.command("run 100000");
    const auto st = lig.state();
    const Body& b = sim.bodies()[0];
    const double dq = (st[0].body.q.coeffs() - b.q.coeffs()).norm(), dw = (st[0].body.w - b.w).norm() / b.w.norm();
    const double de = std::abs(lsgrain::kineticEnergy(st[0].body, s.mass(), I) / e0 - 1), dl = std::abs(angularMomentum(st[0].body, I).norm() / l0 - 1);
    check(flips >= 2, "free rotation about the intermediate axis: " + std::to_string(flips) + " flips of the body's y axis against L in 5 s (>= 2)");
    check(dq <= 1e-12 && dw <= 1e-12, "free rotation, 100000 steps: LIGGGHTS against our engine |dq| " + fmt(dq) + ", |dw|/|w| " + fmt(dw) + " (<= 1e-12)");
    // Each sub-rotation keeps |L| exactly but for round-off (the w <-> L conversions, ~1e-15 a
    // step: 1e-9 over 1e5 steps); the energy to O((w dt)^2) = 1e-6 with no drift (symplectic).
    check(dl <= 1e-9 && de <= 1e-5, "free rotation: |L| changed by " + fmt(dl) + " (<= 1e-9), kinetic energy by " + fmt(de) + " (<= 1e-5)");
}

// --- packing ----------------------------------------------------------------------------------
struct Momenta {
    Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
    double scaleP = 0, scaleL = 0;
};

Momenta momenta(const std::vector<Body>& bodies, const std::vector<std::shared_ptr<const Shape>>& shapes)
{
    Momenta m;
    for (const Body& b : bodies) {
        const Shape& s = *shapes[std::size_t(b.shape)];
        const Eigen::Vector3d p = s.mass() * b.v, l = b.x.cross(p) + angularMomentum(b, s.principalInertia());
        m.P += p, m.L += l, m.scaleP += p.norm(), m.scaleL += l.norm();
    }
    return m;
}

void packingTest(const std::string& dir, const std::string& assets, const std::string& out)
{
    const double density = 2700;
    const int nodes = 400;
    auto shapes = makeShapes(dir, assets, density, nodes);
    double rmax = 0, rmin = 1e300, margin = 1e300;
    for (const auto& s : shapes) rmax = std::max(rmax, s->boundingRadius()), rmin = std::min(rmin, s->boundingRadius()), margin = std::min(margin, s->voxelSize());
    // 200 bodies on a 6 x 6 x 6 lattice, 1.7 bounding radii apart, converging (v = -10 x 1/s) and spinning.
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Body> bodies;
    const double s = 1.7 * rmax;
    for (int k = 0; k < 216 && bodies.size() < 200; ++k) {
        Body b;
        b.shape = int(bodies.size() % 3);
        b.x = s * Eigen::Vector3d(k % 6 - 2.5, (k / 6) % 6 - 2.5, k / 36 - 2.5);
        b.q = randomRotation(gen);
        b.v = -10.0 * b.x + 0.05 * Eigen::Vector3d(u(gen), u(gen), u(gen));
        b.w = 5.0 * Eigen::Vector3d(u(gen), u(gen), u(gen));
        bodies.push_back(b);
    }
    LinearLawParams p;
    p.mode = LinearLawParams::Mode::deepest, p.kn = p.ks = 4e6, p.dampingRatio = 0.2;
    SimulationOptions so;
    so.friction = 0.5, so.nodeMargin = margin, so.initialOverlap = 0.2;
    {  // Prelude in our engine: the cloud is herded to the centre (v = -10 x, reset every 20 steps,
       // locally damped) until it is a packing with 250 contacts.
        SimulationOptions pre = so;
        pre.localDamping = 0.3;
        Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), pre);
        for (const Body& b : bodies) sim.addBody(b);
        for (int k = 0; k < 20000 && sim.contacts().size() < 250; ++k) {
            if (k % 20 == 0)
                for (int i = 0; i < int(bodies.size()); ++i) sim.body(i).v = -10.0 * sim.bodies()[std::size_t(i)].x;
            sim.step();
        }
        bodies = sim.bodies();
        if (rank == 0) std::printf("prelude: %ld steps, %zu contacts, dt %.3g s\n", sim.steps(), sim.contacts().size(), sim.dt());
    }
    Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), so);
    for (const Body& b : bodies) sim.addBody(b);
    sim.computeForces();
    const double dt = sim.dt();
    const Momenta m0 = momenta(sim.bodies(), shapes);
    std::size_t maxContacts = 0, contactSteps = 0;
    for (int k = 0; k < 500; ++k) sim.step(), maxContacts = std::max(maxContacts, sim.contacts().size()), contactSteps += sim.contacts().size();
    const Momenta m1 = momenta(sim.bodies(), shapes);

    LiggghtsSession lig(8 * rmax * 3, 3, dir + "/log.packing");
    lig.addBodies(bodies, shapes);
    lig.command("neighbor " + std::to_string(0.2 * rmin) + " bin");
    lig.command("neigh_modify delay 0");
    lig.command(pairStyle(dir, p, density, nodes, 0.5, margin));
    lig.command("pair_coeff * *");
    char ts[80];
    std::snprintf(ts, sizeof ts, "timestep %.17g", dt);
    lig.command(ts);
    lig.command("fix integrate all lsgrain/nve");
    lig.command("run 500");
    const auto st = lig.state();
    std::vector<Body> end;
    double dx = 0, dq = 0, moved = 0;
    for (std::size_t k = 0; k < st.size(); ++k) {
        const Body& b = sim.bodies()[k];
        end.push_back(st[k].body);
        dx = std::max(dx, (st[k].body.x - b.x).norm() / rmin);
        dq = std::max(dq, std::min((st[k].body.q.coeffs() - b.q.coeffs()).norm(), (st[k].body.q.coeffs() + b.q.coeffs()).norm()));
        moved = std::max(moved, (b.x - bodies[k].x).norm() / rmin);
    }
    const Momenta l1 = momenta(end, shapes);
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    check(maxContacts > 100, "packing: up to " + std::to_string(maxContacts) + " touching contacts (> 100), " + std::to_string(contactSteps) +
                                 " contact-steps in 500 steps, bodies moved up to " + fmt(moved) + " r_min");
    // The same functions on the same bits; only the order of each body's force sum differs
    // (contact list vs neighbour list): round-off, grown by the packing's chaos over 500 steps.
    check(dx <= 1e-9 && dq <= 1e-9, "packing, " + std::to_string(ranks) + " ranks vs our engine after 500 steps: max |dx|/r_min " + fmt(dx) +
                                        ", max |dq| " + fmt(dq) + " (<= 1e-9)");
    // Pair loads are equal and opposite, their moments balance: conserved to round-off (1e-12 of the sum of |p|).
    const double dP = (m1.P - m0.P).norm() / m0.scaleP, dL = (m1.L - m0.L).norm() / m0.scaleL;
    const double lP = (l1.P - m0.P).norm() / m0.scaleP, lL = (l1.L - m0.L).norm() / m0.scaleL;
    check(dP <= 1e-12 && dL <= 1e-12 && lP <= 1e-12 && lL <= 1e-12, "packing: momentum change / sum |p|: engine " + fmt(dP) + " linear, " + fmt(dL) +
                                                                       " angular; LIGGGHTS " + fmt(lP) + ", " + fmt(lL) + " (<= 1e-12)");
    if (rank == 0) {
        std::ofstream f(out);
        f.precision(17);
        f << rmin << "\n";
        for (const Body& b : end) f << b.x.transpose() << " " << b.q.coeffs().transpose() << "\n";
    }
}

void agreeTest(const std::vector<std::string>& files)
{
    std::vector<std::vector<double>> all;
    double rmin = 0;
    for (const auto& f : files) {
        std::ifstream in(f);
        in >> rmin;
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        check(!v.empty(), f + ": " + std::to_string(v.size() / 7) + " bodies");
        all.push_back(v);
    }
    for (std::size_t r = 1; r < all.size(); ++r) {
        double dx = 0, dq = 0;
        const bool same = all[r].size() == all[0].size();
        for (std::size_t k = 0; same && k < all[0].size(); ++k)
            (k % 7 < 3 ? dx : dq) = std::max(k % 7 < 3 ? dx : dq, std::abs(all[r][k] - all[0][k]) / (k % 7 < 3 ? rmin : 1.0));
        check(same && dx <= 1e-9 && dq <= 1e-9, files[r] + " vs " + files[0] + ": max |dx|/r_min " + fmt(dx) + ", max |dq| " + fmt(dq) + " (<= 1e-9)");
    }
}

// pairSettingsArguments -> parsePairSettings gives every setting back, each double bit for bit
// (values whose shortest decimal needs 17 digits, a subnormal, the extremes).
void settingsTest()
{
    LiggghtsPairSettings s;
    s.library = "/tmp/lib/shapes.txt", s.grid = "A30.0", s.density = 2650.0 / 3, s.scale = 0.1 + 0.2, s.margin = 1e-300 / 3;
    s.nodes = 2000, s.friction = std::nextafter(0.5, 1.0), s.bothDirections = false, s.setAtoms = false;
    s.law.mode = LinearLawParams::Mode::traction, s.law.kn = 4e6 * 2000 / 3.0e-4, s.law.ks = 4.9e-324, s.law.knArea = 1.7976931348623157e308;
    s.law.ksArea = 1.0 / 7, s.law.noAttraction = true, s.law.restitution = 0, s.law.dampingRatio = std::sqrt(2.0) / 10;
    const LiggghtsPairSettings r = parsePairSettings(pairSettingsArguments(s));
    auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    check(r.library == s.library && r.grid == s.grid && r.nodes == s.nodes && r.bothDirections == s.bothDirections && r.setAtoms == s.setAtoms &&
              r.law.mode == s.law.mode && r.law.noAttraction == s.law.noAttraction,
          "pair settings round trip: names, counts and flags");
    check(same(r.density, s.density) && same(r.scale, s.scale) && same(r.margin, s.margin) && same(r.friction, s.friction) &&
              same(r.law.kn, s.law.kn) && same(r.law.ks, s.law.ks) && same(r.law.knArea, s.law.knArea) && same(r.law.ksArea, s.law.ksArea) &&
              same(r.law.restitution, s.law.restitution) && same(r.law.dampingRatio, s.law.dampingRatio),
          "pair settings round trip: every number bit for bit");
    s.law.restitution = 0.1 * 3;  // the other damping keyword
    check(same(parsePairSettings(pairSettingsArguments(s)).law.restitution, s.law.restitution), "pair settings round trip: restitution");
}

}  // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    const std::string mode = argc > 1 ? argv[1] : "";
    openvdb::initialize();
    try {
        if (mode == "pair" && argc == 4) pairTest(argv[2], argv[3]), wallTest(argv[2], argv[3]), rotationTest(argv[2], argv[3]);
        else if (mode == "packing" && argc == 5) packingTest(argv[2], argv[3], argv[4]);
        else if (mode == "agree" && argc >= 4) agreeTest(std::vector<std::string>(argv + 2, argv + argc));
        else if (mode == "settings") settingsTest();
        else check(false, "usage: test_liggghts pair DIR ASSETS | packing DIR ASSETS OUT | agree OUT... | settings");
    } catch (const std::exception& e) {
        check(false, std::string("exception: ") + e.what());
    }
    MPI_Finalize();
    return failures == 0 ? 0 : 1;
}
