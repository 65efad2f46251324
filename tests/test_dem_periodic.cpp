// The periodic cell (dem/periodic_cell.h, dem/periodic_broad_phase.h, Simulation::setPeriodicCell):
// contacts across the faces, momentum, the Love-Weber stress of an image contact, the cell's
// deformation against exp(L t), re-entry at the opposite face, checkpoints, threads, bad input.
#include "dem_support.h"
#include "lsgrain/dem/love_weber.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <tbb/global_control.h>

using namespace lsgrain;
using Mode = LinearLawParams::Mode;

namespace {

constexpr double kCell = 0.1;  // m, the cube [-0.05, 0.05]^3

std::shared_ptr<const Shape> ellipsoid()
{
    const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    return test::shapeOf(*test::ellipsoidGrid(Eigen::Vector3d(0.012, 0.009, 0.007), Q, Eigen::Vector3d::Zero(), 0.0006), 800);
}

Body at(const Eigen::Vector3d& x, const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
        const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity())
{
    Body b;
    b.x = x, b.v = v, b.q = q;
    return b;
}

Simulation cellSim(const std::shared_ptr<const Shape>& s, const LinearLawParams& p, const SimulationOptions& o)
{
    Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
    sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d::Constant(kCell)));
    return sim;
}

}  // namespace

TEST_CASE("a pair touching across a face has the forces and torques of the same pair inside the cell", "[dem][periodic]")
{
    const auto s = ellipsoid();
    LinearLawParams p;
    p.kn = 2e4, p.ks = 2e4, p.dampingRatio = 0.2;
    SimulationOptions o;
    o.dt = 1e-6, o.friction = 0.5, o.initialOverlap = 0.2;
    const Eigen::Quaterniond qb(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()));
    const Eigen::Vector3d u = Eigen::Vector3d(1, 0.2, -0.1).normalized(), va(0.01, -0.02, 0.005), vb(-0.03, 0.01, 0);
    // b along u from a: the first separation (0.1 mm steps) where they touch, less 0.3 mm.
    double sep = 0.03;
    for (; sep > 0.01; sep -= 1e-4) {
        Simulation probe = cellSim(s, p, o);
        probe.addBody(at(Eigen::Vector3d::Zero())), probe.addBody(at(sep * u, Eigen::Vector3d::Zero(), qb));
        probe.computeForces();
        if (!probe.contacts().empty()) break;
    }
    const Eigen::Vector3d d = (sep - 3e-4) * u;
    Simulation inside = cellSim(s, p, o), across = cellSim(s, p, o);
    inside.addBody(at(Eigen::Vector3d(-0.01, 0, 0), va)), inside.addBody(at(Eigen::Vector3d(-0.01, 0, 0) + d, vb, qb));
    // a near the +x face, b's image beyond it: b itself sits near the -x face.
    const Eigen::Vector3d xa(0.04, 0.03, -0.02);
    across.addBody(at(xa, va)), across.addBody(at(xa + d - Eigen::Vector3d(kCell, 0, 0), vb, qb));
    inside.step(), across.step();  // one step: the tangential spring and the dashpot act too
    REQUIRE(inside.contacts().size() == 1);
    REQUIRE(across.contacts().size() == 1);
    const ContactRecord& ci = inside.contacts()[0];
    const ContactRecord& ca = across.contacts()[0];
    std::printf("pair inside / across the +x face: |F| %.6e / %.6e N, |T_a| %.6e / %.6e N m, image shift (%g, %g, %g) m\n", inside.force(0).norm(),
                across.force(0).norm(), inside.torque(0).norm(), across.torque(0).norm(), ca.shift.x(), ca.shift.y(), ca.shift.z());
    CHECK(ci.shift.isZero());
    CHECK((ca.shift - Eigen::Vector3d(kCell, 0, 0)).norm() < 1e-15);
    // The same relative geometry placed 0.05 m further: positions round differently at 1e-17 m,
    // ~1e-13 of a voxel, so the forces agree to far better than 1e-9.
    for (int i = 0; i < 2; ++i) {
        CHECK((inside.force(i) - across.force(i)).norm() <= 1e-9 * inside.force(0).norm());
        CHECK((inside.torque(i) - across.torque(i)).norm() <= 1e-9 * inside.torque(0).norm() + 1e-15);
    }
    CHECK(ci.ft.norm() > 0);  // the tangential part was tested too
}

TEST_CASE("momentum is conserved through a collision across a face while a body crosses it", "[dem][periodic]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 1000);
    LinearLawParams p;
    p.mode = Mode::deepest, p.kn = 200, p.ks = 200;  // a soft contact: ~0.02 s long, long enough for b to cross
    SimulationOptions o;
    o.dt = 2e-5, o.friction = 0.3;
    Simulation sim = cellSim(s, p, o);
    // b's image at x + 0.1 touches a (centres 0.0198 apart, the spheres' radius 0.01); b crosses -x within ~2 ms.
    sim.addBody(at(Eigen::Vector3d(0.0302, 0.0, 0.0), Eigen::Vector3d(0.05, 0, 0)));
    sim.addBody(at(Eigen::Vector3d(-0.0499, 0.004, 0.0), Eigen::Vector3d(-0.05, 0, 0)));
    const Eigen::Vector3i n(1, 0, 0);  // b's image that a meets, in unwrapped cell offsets
    const double m = s->mass();
    auto momentum = [&](Eigen::Vector3d& P, Eigen::Vector3d& L) {
        P.setZero(), L.setZero();
        for (int i = 0; i < 2; ++i) {
            const Body& b = sim.bodies()[std::size_t(i)];
            Eigen::Vector3d X = b.x + sim.cell().H * sim.images()[std::size_t(i)].cast<double>();
            if (i == 1) X += sim.cell().H * n.cast<double>();
            const Eigen::Matrix3d R = b.q.toRotationMatrix();  // body (principal) frame -> world
            P += m * b.v, L += m * X.cross(b.v) + R * s->principalInertia().asDiagonal() * R.transpose() * b.w;
        }
    };
    Eigen::Vector3d P0, L0, P1, L1;
    momentum(P0, L0);
    int touching = 0, crossedWhileTouching = 0;
    for (int k = 0; k < 3000; ++k) {
        sim.step();
        touching += int(sim.contacts().size());
        crossedWhileTouching += !sim.contacts().empty() && sim.images()[1] == Eigen::Vector3i(-1, 0, 0);
    }
    momentum(P1, L1);
    std::printf("collision across the face: %d steps touching, %d of them with b through the -x face; P %.3e -> %.3e kg m/s, "
                "|L - L0| %.2e of %.2e kg m^2/s, a's v_x %.4f m/s\n",
                touching, crossedWhileTouching, P0.norm(), P1.norm(), (L1 - L0).norm(), L0.norm(), sim.bodies()[0].v.x());
    REQUIRE(touching > 100);              // they collided
    CHECK(crossedWhileTouching > 10);     // b crossed the face during the contact
    CHECK(sim.bodies()[0].v.x() < 0);     // a bounced back
    // Equal and opposite forces, torques about each centre from the same point: velocity Verlet
    // keeps both exactly but for the rounding of 3000 steps of sums (~1e-13 of the values) and,
    // for L, the voxelized sphere's slightly unequal principal moments in the rotation update.
    CHECK((P1 - P0).norm() <= 1e-10 * m * 0.05);
    CHECK((L1 - L0).norm() <= 1e-8 * L0.norm());
}

TEST_CASE("a contact across the face: Love-Weber stress f (x) l / V with the image branch", "[dem][periodic]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 1000);
    LinearLawParams p;
    p.kn = 1e4, p.ks = 1e4;
    SimulationOptions o;
    o.dt = 1e-6, o.initialOverlap = 0.2;
    Simulation sim = cellSim(s, p, o);
    const Eigen::Vector3d xa(0.0, 0.0, 0.045), xb(0.003, -0.002, -0.035836);  // b's image at z + 0.1: 0.0195 m from a
    sim.addBody(at(xa)), sim.addBody(at(xb));
    sim.computeForces();
    REQUIRE(sim.contacts().size() == 1);
    const ContactRecord& c = sim.contacts()[0];
    const Eigen::Vector3d f = c.fn + c.ft, l = xa - (xb + Eigen::Vector3d(0, 0, kCell));  // independent: the image by hand
    const Eigen::Matrix3d expect = f * l.transpose() / std::pow(kCell, 3);
    const Eigen::Matrix3d sigma = loveWeberStress(sim.contacts(), sim.bodies(), sim.cell().volume());
    std::printf("image contact: |f| %.4e N, |l| %.4f m, sigma_zz %.6e Pa (f l / V %.6e)\n", f.norm(), l.norm(), sigma(2, 2), expect(2, 2));
    CHECK(l.norm() < 0.02);  // the short branch, not the 0.08 m one through the cell
    CHECK((sigma - expect).norm() <= 1e-12 * expect.norm());
    CHECK(sigma(2, 2) > 0);  // compression positive
}

TEST_CASE("a cell deformed by a velocity gradient ends at exp(L t) H0, a resting body with it", "[dem][periodic]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 500);
    SimulationOptions o;
    o.dt = 2e-5;
    Simulation sim = cellSim(s, LinearLawParams{}, o);
    const Eigen::Vector3d x0(0.02, -0.01, 0.03);
    sim.addBody(at(x0));
    const double a = 0.2, b = -0.1, c = 0.05, g = 0.15, T = 1.0;  // 1/s: stretches and a shear xy
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L(0, 0) = a, L(1, 1) = b, L(2, 2) = c, L(0, 1) = g;
    sim.setVelocityGradient(L);
    const long n = long(std::lround(T / o.dt));
    sim.run(n);
    // exp(L T) of this upper-triangular L, by hand.
    Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
    E(0, 0) = std::exp(a * T), E(1, 1) = std::exp(b * T), E(2, 2) = std::exp(c * T);
    E(0, 1) = g * (std::exp(a * T) - std::exp(b * T)) / (a - b);
    const Eigen::Matrix3d H = E * kCell;
    const PeriodicCell& cell = sim.cell();
    // The body: the affine image of where it started about the fixed centre (the origin of this
    // cell), moved back into the cell by whole cells.
    const Eigen::Vector3d X = E * x0;
    const Eigen::Vector3d X1 = sim.bodies()[0].x + cell.H * sim.images()[0].cast<double>();
    std::printf("cell after %ld steps of L: H_xx %.12f (exp %.12f), H_xy %.12f (%.12f) m; body (%.9f, %.9f, %.9f) m, expected (%.9f, %.9f, %.9f)\n",
                n, cell.H(0, 0), H(0, 0), cell.H(0, 1), H(0, 1), X1.x(), X1.y(), X1.z(), X.x(), X.y(), X.z());
    // exp(L dt) per step to its 6th-order series (exact in doubles at |L dt| = 4e-6): only the
    // rounding of 5e4 products remains, ~1e-11.
    CHECK((cell.H - H).norm() <= 1e-10 * H.norm());
    CHECK((X1 - X).norm() <= 1e-10 * kCell);
    CHECK(sim.bodies()[0].v.isZero());  // it rests in the mean flow
}

TEST_CASE("a body leaving one face re-enters the opposite one with the same velocity plus the cell's", "[dem][periodic]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 500);
    SimulationOptions o;
    o.dt = 2e-5;
    Simulation sim = cellSim(s, LinearLawParams{}, o);
    const Eigen::Vector3d v(0.3, -0.1, 0.05);
    sim.addBody(at(Eigen::Vector3d(0.045, -0.02, 0.01), v));
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L(0, 0) = -0.05;  // a slowly shortening x axis
    sim.setVelocityGradient(L);
    Eigen::Vector3d flowBefore = Eigen::Vector3d::Zero();
    int step = 0;
    while (sim.images()[0].isZero() && step < 5000) flowBefore = sim.cell().flow(sim.bodies()[0].x), sim.step(), ++step;
    const Body& b = sim.bodies()[0];
    const Eigen::Vector3d flowAfter = sim.cell().flow(b.x);
    std::printf("crossed +x after %d steps: x %.5f m, v (%g, %g, %g) m/s, mean flow %.4f -> %.4f m/s\n", step, b.x.x(), b.v.x(), b.v.y(), b.v.z(),
                flowBefore.x(), flowAfter.x());
    REQUIRE(sim.images()[0] == Eigen::Vector3i(1, 0, 0));
    CHECK(b.x.x() < -0.04);  // at the -x face
    CHECK(b.v == v);         // its own velocity unchanged, bit for bit
    // The total velocity jumped by the flow's difference across the cell, -L H e_x.
    // 1e-3: the one step it moved meanwhile changes the flow by 3e-7 m/s of 0.005.
    CHECK(flowAfter.x() - flowBefore.x() == Approx(0.05 * sim.cell().H(0, 0)).epsilon(1e-3));
}

TEST_CASE("periodic runs: a checkpoint continues bit-identically, 1 and 2 threads give the same bits", "[dem][periodic]")
{
    const auto s = ellipsoid();
    LinearLawParams p;
    p.kn = 2e4, p.ks = 2e4, p.dampingRatio = 0.1;
    SimulationOptions o;
    o.dt = 2e-6, o.friction = 0.5, o.localDamping = 0.1, o.initialOverlap = 0.3;
    auto make = [&] {
        Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
        sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d(0.1, 0.09, 0.08)));
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> U(-0.05, 0.05), V(-0.2, 0.2);
        for (int i = 0; i < 40; ++i) {  // a 4 x 5 x 2 lattice of 0.02 m spacing, jittered: contacts across every face
            const Eigen::Vector3d x(-0.04 + 0.025 * (i % 4), -0.04 + 0.018 * ((i / 4) % 5), -0.03 + 0.04 * (i / 20));
            sim.addBody(at(x + 0.002 * Eigen::Vector3d(U(rng), U(rng), U(rng)), Eigen::Vector3d(V(rng), V(rng), V(rng))));
        }
        Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
        L(0, 0) = -2, L(1, 1) = -1, L(0, 2) = 0.5;
        sim.setVelocityGradient(L);
        return sim;
    };
    std::vector<Body> one, two;
    std::stringstream saved;
    long crossContacts = 0;
    for (const int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        Simulation sim = make();
        sim.run(300);
        if (threads == 1) sim.save(saved);
        sim.run(300);
        for (const auto& c : sim.contacts()) crossContacts += !c.shift.isZero();
        (threads == 1 ? one : two) = sim.bodies();
    }
    Simulation resumed = make();
    resumed.load(saved);
    resumed.run(300);
    auto same = [](const std::vector<Body>& x, const std::vector<Body>& y) {
        bool eq = x.size() == y.size();
        for (std::size_t i = 0; eq && i < x.size(); ++i)
            eq = x[i].x == y[i].x && x[i].v == y[i].v && x[i].q.coeffs() == y[i].q.coeffs() && x[i].w == y[i].w;
        return eq;
    };
    std::printf("periodic packing of 40: %ld contacts across faces at the end (both runs); 1 vs 2 threads %s, resumed %s\n", crossContacts,
                same(one, two) ? "identical" : "differ", same(one, resumed.bodies()) ? "identical" : "differs");
    CHECK(crossContacts > 0);
    CHECK(same(one, two));
    CHECK(same(one, resumed.bodies()));
}

TEST_CASE("periodic cells refuse what they cannot run", "[dem][periodic]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 500);
    auto law = std::make_shared<LinearContactLaw>(LinearLawParams{});
    auto message = [](const std::function<void()>& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    {
        Simulation sim({s}, law);
        PeriodicCell c = PeriodicCell::box(Eigen::Vector3d(0.1, 0.0, 0.1));
        CHECK_THAT(message([&] { sim.setPeriodicCell(c); }), Catch::Contains("positive volume"));
        c = PeriodicCell::box(Eigen::Vector3d(0.1, -0.1, 0.1));
        CHECK_THAT(message([&] { sim.setPeriodicCell(c); }), Catch::Contains("positive volume"));
    }
    {
        Simulation sim({s}, law);
        sim.addWall(Wall{});
        CHECK_THAT(message([&] { sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d::Constant(0.1))); }), Catch::Contains("no walls"));
    }
    {
        Simulation sim({s}, law);
        sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d::Constant(0.1)));
        CHECK_THAT(message([&] { sim.addWall(Wall{}); }), Catch::Contains("no walls"));
    }
    {
        // A body 0.02 m across needs D + skin = 0.021 m (skin 0.1 r) not to reach its own image:
        // 0.02 m is refused, 0.025 m runs.
        Simulation sim({s}, law);
        sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d(0.1, 0.02, 0.1)));
        sim.addBody(at(Eigen::Vector3d::Zero()));
        const std::string m = message([&] { sim.computeForces(); });
        std::printf("narrow cell: %s\n", m.c_str());
        CHECK_THAT(m, Catch::Contains("minimum-image width") && Catch::Contains("width 0.02 m") && Catch::Contains("bounding diameter D = 0.02"));
        Simulation wide({s}, law);
        wide.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d(0.1, 0.025, 0.1)));
        wide.addBody(at(Eigen::Vector3d::Zero()));
        CHECK_NOTHROW(wide.computeForces());
    }
    {
        Simulation sim({s}, law);
        sim.addBody(at(Eigen::Vector3d::Zero()));
        CHECK_THAT(message([&] { sim.setVelocityGradient(Eigen::Matrix3d::Identity()); }), Catch::Contains("needs a periodic cell"));
    }
}
