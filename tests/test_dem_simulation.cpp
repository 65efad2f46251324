// LS-DEM Simulation (dem/simulation.h): friction on a slope, torque-free rotation, energy in an
// undamped packing, order and thread independence, bad input.
#include "dem_support.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tbb/global_control.h>

using namespace lsgrain;
using Mode = LinearLawParams::Mode;

TEST_CASE("block on an inclined wall: sticks below atan(mu), slides above with g (sin - mu cos)", "[dem]")
{
    const double a = 0.01, c = 0.005, mu = 0.5, g = 9.81;  // 20 x 20 x 10 mm block
    const auto s = test::shapeOf(*test::boxGrid(a, a, c, 0.0005), 2000);
    for (const double deg : {20.0, 35.0}) {
        const double th = deg * M_PI / 180;
        LinearLawParams p;
        p.kn = 1e4;  // N/m per node: ~500 nodes on the bottom face, ~5e6 N/m in all
        p.ks = 1e4;
        p.dampingRatio = 0.5;
        SimulationOptions o;
        o.dt = 2e-6;
        o.gravity = g * Eigen::Vector3d(std::sin(th), 0, -std::cos(th));  // the slope is the wall z = 0
        Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
        Body b;
        // The shape's principal frame of a 2:2:1 box has its short axis first: put it along z.
        const Eigen::Matrix3d Rm = s->rotation().transpose();  // grid axes in the body frame...
        b.q = Eigen::Quaterniond(Rm).normalized();              // ...so the block sits as it was built
        b.x = Eigen::Vector3d(0, 0, c);
        sim.addBody(b);
        Wall w;
        w.friction = mu;
        sim.addWall(w);
        sim.run(5000);  // 10 ms: the bounce of the landing is damped out
        const double x1 = sim.bodies()[0].x.x(), v1 = sim.bodies()[0].v.x(), t1 = sim.time();
        sim.run(15000);
        const double x2 = sim.bodies()[0].x.x(), v2 = sim.bodies()[0].v.x(), t2 = sim.time();
        const double acc = (v2 - v1) / (t2 - t1), expect = g * (std::sin(th) - mu * std::cos(th));
        std::printf("block on a %.0f deg slope, mu %.1f: moved %.3e m in %.3f s, acceleration %.4f m/s^2 (g(sin - mu cos) %.4f), "
                    "%d penetrating nodes, sliding %d\n",
                    deg, mu, x2 - x1, t2 - t1, acc, expect, sim.contacts().empty() ? 0 : sim.contacts()[0].nodes,
                    sim.contacts().empty() ? -1 : int(sim.contacts()[0].sliding));
        REQUIRE(sim.contacts().size() == 1);
        if (expect < 0) {
            CHECK(std::abs(x2 - x1) < 1e-6);  // held by the tangential spring (static deflection ~1e-8 m)
            CHECK_FALSE(sim.contacts()[0].sliding);
        } else {
            CHECK(acc == Approx(expect).epsilon(0.01));  // the acceptance tolerance
            CHECK(sim.contacts()[0].sliding);
        }
    }
}

TEST_CASE("torque-free asymmetric body: energy and angular momentum kept over 1e5 steps, intermediate-axis spin flips", "[dem]")
{
    const Eigen::Vector3d axes(0.01, 0.007, 0.004);
    const auto s = test::shapeOf(*test::ellipsoidGrid(axes, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0004), 500);
    SimulationOptions o;
    o.dt = 1e-5;
    Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
    Body b;
    b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
    b.w = b.q * Eigen::Vector3d(0.05, 50, 0.05);  // about the intermediate axis (body y), 50 rad/s: w dt = 5e-4
    sim.addBody(b);
    const Eigen::Vector3d& I = s->principalInertia();
    const Eigen::Vector3d L0 = angularMomentum(sim.bodies()[0], I);
    const double E0 = sim.kineticEnergy();
    double worstE = 0, minLy = 1;
    int flips = 0;
    double lastSign = 1;
    for (int k = 0; k < 100000; ++k) {
        sim.step();
        worstE = std::max(worstE, std::abs(sim.kineticEnergy() / E0 - 1));
        const Eigen::Vector3d Lb = sim.bodies()[0].q.conjugate() * angularMomentum(sim.bodies()[0], I);
        const double ly = Lb.y() / Lb.norm();
        minLy = std::min(minLy, ly);
        if (std::abs(ly) > 0.9 && ly * lastSign < 0) ++flips, lastSign = ly;
    }
    const Eigen::Vector3d L = angularMomentum(sim.bodies()[0], I);
    std::printf("torque-free body, 1e5 steps (w dt 5e-4): max |E/E0 - 1| %.2e, |L - L0|/|L0| %.2e, body-frame L_y/|L| reached %.3f, "
                "%d flips\n",
                worstE, (L - L0).norm() / L0.norm(), minLy, flips);
    CHECK(worstE < 1e-6);  // the acceptance limit; the splitting's energy error is O((w dt)^2)
    CHECK((L - L0).norm() < 1e-6 * L0.norm());
    CHECK(minLy < -0.9);  // Dzhanibekov: the spin turns over
    CHECK(flips >= 1);
}

namespace {

struct State {
    std::vector<Body> bodies;
    std::vector<Wall> walls;
};

std::vector<std::shared_ptr<const Shape>> packingShapes()
{
    static const auto s1 = test::shapeOf(*test::ellipsoidGrid({0.005, 0.004, 0.003}, Eigen::Matrix3d::Identity(), {0, 0, 0}, 0.0002), 500);
    static const auto s2 = test::shapeOf(*test::ellipsoidGrid({0.004, 0.004, 0.0035}, Eigen::Matrix3d::Identity(), {0, 0, 0}, 0.0002), 500);
    return {s1, s2};
}

/// n ellipsoids of two shapes on a lattice in a box of six walls, random orientations and
/// velocities (seeded), then the walls pushed in by 15 % each with local damping (solid fraction
/// 0.2 -> 0.6): a dense, agitated packing, made once.
const State& densePacking(int n)
{
    static std::map<int, State> made;
    if (made.count(n)) return made[n];
    const auto shapes = packingShapes();
    LinearLawParams p;
    p.kn = 2e4;
    SimulationOptions o;
    o.dt = 2e-6;
    o.localDamping = 0.3;
    Simulation sim(shapes, std::make_shared<LinearContactLaw>(p), o);
    const int side = int(std::ceil(std::cbrt(double(n))));
    const double pitch = 2 * shapes[0]->boundingRadius() + 2e-4, L = side * pitch, v = 1.0, steps = 0.15 * L / v / o.dt;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int k = 0; k < n; ++k) {
        Body b;
        b.shape = k % 2;
        b.x = (Eigen::Vector3d(k % side, (k / side) % side, k / (side * side)) + Eigen::Vector3d::Constant(0.5)) * pitch -
              Eigen::Vector3d::Constant(L / 2);
        b.q = Eigen::Quaterniond(Eigen::Vector4d(U(rng), U(rng), U(rng), U(rng)).normalized());
        b.v = Eigen::Vector3d(U(rng), U(rng), U(rng));  // m/s
        sim.addBody(b);
    }
    for (int a = 0; a < 3; ++a)
        for (const double sgn : {-1.0, 1.0}) {
            Wall w;
            w.normal = -sgn * Eigen::Vector3d::Unit(a);
            w.point = sgn * (L / 2) * Eigen::Vector3d::Unit(a);
            w.velocity = v * w.normal;
            sim.addWall(w);
        }
    sim.run(long(steps));
    State st{sim.bodies(), sim.walls()};
    for (Wall& w : st.walls) w.velocity.setZero();
    for (Body& b : st.bodies) b.v += 0.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));  // stir
    return made[n] = st;
}

Simulation packing(int n, const LinearLawParams& p, const SimulationOptions& o, bool reversed = false)
{
    State st = densePacking(n);
    if (reversed) std::reverse(st.bodies.begin(), st.bodies.end());
    Simulation sim(packingShapes(), std::make_shared<LinearContactLaw>(p), o);
    for (const Body& b : st.bodies) sim.addBody(b);
    for (const Wall& w : st.walls) sim.addWall(w);
    return sim;
}

}  // namespace

TEST_CASE("frictionless undamped packing of 200 bodies: total energy drift < 0.5 % over 1e4 steps", "[dem]")
{
    LinearLawParams p;
    p.kn = 2e4;  // N/m per node
    SimulationOptions o;
    o.dt = 2e-6;
    o.initialOverlap = 0.25;  // the packing was made under load
    Simulation sim = packing(200, p, o);
    sim.computeForces();
    const double E0 = sim.kineticEnergy() + sim.elasticEnergy();
    double worst = 0;
    long contacts = 0, maxContacts = 0;
    for (int k = 0; k < 10000; ++k) {
        sim.step();
        worst = std::max(worst, std::abs((sim.kineticEnergy() + sim.elasticEnergy()) / E0 - 1));
        contacts += long(sim.contacts().size());
        maxContacts = std::max(maxContacts, long(sim.contacts().size()));
    }
    std::printf("packing of 200, 1e4 steps: max |E/E0 - 1| %.2e, mean contacts %.1f (max %ld), final kinetic share %.3f\n", worst,
                double(contacts) / 1e4, maxContacts, sim.kineticEnergy() / (sim.kineticEnergy() + sim.elasticEnergy()));
    CHECK(contacts > 100000);  // it is a packing: > 10 contacts on average
    CHECK(worst < 0.005);      // the acceptance limit
}

TEST_CASE("same forces whatever the body order, 1 and 2 threads give identical trajectories", "[dem]")
{
    LinearLawParams p;
    p.kn = 2e4;
    p.dampingRatio = 0.1;
    SimulationOptions o;
    o.dt = 2e-6;
    o.friction = 0.5;
    o.localDamping = 0.1;
    o.initialOverlap = 0.25;
    const int n = 64;
    for (const bool both : {true, false}) {
    o.bothDirections = both;  // false: one body's nodes per pair, chosen by radius and centroid, not by order
    Simulation fwd = packing(n, p, o), rev = packing(n, p, o, true);
    fwd.computeForces(), rev.computeForces();
    double worst = 0, scale = 0;
    for (int i = 0; i < n; ++i) {
        worst = std::max(worst, (fwd.force(i) - rev.force(n - 1 - i)).norm());
        scale = std::max(scale, fwd.force(i).norm());
    }
    // Pair by pair: (a, b) forward is (n-1-b, n-1-a) reversed, so the first body swaps: the force
    // on it must be the exact negative (the symmetric two-direction rule).
    std::map<std::pair<int, int>, Eigen::Vector3d> pairForce;
    for (const ContactRecord& c : rev.contacts())
        if (c.b >= 0) pairForce[{n - 1 - c.b, n - 1 - c.a}] = c.fn + c.ft;
    int pairs = 0, exact = 0;
    for (const ContactRecord& c : fwd.contacts())
        if (c.b >= 0) ++pairs, exact += pairForce.count({c.a, c.b}) && pairForce[{c.a, c.b}] == -(c.fn + c.ft);
    std::printf("body order reversed (%s): %d body pairs, %d with bit-identical (negated) forces; max |F - F_rev| on a body %.2e of "
                "max %.2e N\n",
                both ? "both directions" : "one direction", pairs, exact, worst, scale);
    REQUIRE(pairs > 20);
    CHECK(exact == pairs);
    CHECK(worst <= 1e-13 * scale);  // a body's sum runs over its contacts in another order: rounding
    }
    o.bothDirections = true;
    std::vector<Body> one, two;
    for (const int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        Simulation sim = packing(n, p, o);
        sim.run(300);
        (threads == 1 ? one : two) = sim.bodies();
    }
    bool same = true;
    for (int i = 0; i < n; ++i)
        same &= one[std::size_t(i)].x == two[std::size_t(i)].x && one[std::size_t(i)].v == two[std::size_t(i)].v &&
                one[std::size_t(i)].q.coeffs() == two[std::size_t(i)].q.coeffs() && one[std::size_t(i)].w == two[std::size_t(i)].w;
    CHECK(same);  // bit for bit
}

TEST_CASE("bad input and blow-ups stop with a message", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 500);
    auto law = std::make_shared<LinearContactLaw>(LinearLawParams{});
    auto message = [](const std::function<void()>& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    Body nan;
    nan.v.x() = std::nan("");
    CHECK(message([&] { Simulation(std::vector<std::shared_ptr<const Shape>>{s}, law).addBody(nan); }).find("non-finite") != std::string::npos);
    SimulationOptions big;
    big.dt = 1e-3;  // m = 0.0113 kg, kn = 4e6 N/m: the limit is ~sqrt(m/kn) = 5e-5 s
    const std::string tooBig = message([&] {
        Simulation sim({s}, law, big);
        sim.addBody(Body{});
        sim.step();
    });
    CHECK(tooBig.find("stability limit") != std::string::npos);
    const std::string overlap = message([&] {
        Simulation sim({s}, law);
        Body a, b;
        b.x.x() = 0.017;  // 3 mm overlap of 10 mm spheres
        sim.addBody(a), sim.addBody(b);
        sim.step();
    });
    CHECK(overlap.find("initial overlap between body 0 and body 1") != std::string::npos);
    const std::string blow = message([&] {
        SimulationOptions o;
        o.dt = 1e-6;
        Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{LinearLawParams::Mode::deepest, 10.0, 10.0}), o);
        Body a;
        a.x.z() = 0.0101, a.v.z() = -50;  // a soft contact hit at 50 m/s goes deep
        sim.addBody(a);
        sim.addWall(Wall{});
        sim.run(100000);
    });
    std::printf("messages: '%s' / '%s' / '%s'\n", tooBig.c_str(), overlap.c_str(), blow.c_str());
    CHECK(blow.find("blow-up") != std::string::npos);
    CHECK_THROWS_AS(LinearContactLaw(LinearLawParams{LinearLawParams::Mode::node, -1.0}), Error);
}

TEST_CASE("15000 bodies of 75 shapes cost little more than the 75 shapes", "[dem]")
{
    std::vector<std::shared_ptr<const Shape>> shapes;
    std::size_t shapeBytes = 0;
    for (int k = 0; k < 75; ++k) {  // small spheres of 75 sizes (10 voxels per radius, 200 nodes)
        const double r = 0.004 * (1 + 0.005 * k);  // 4 to 5.5 mm, on a 12 mm lattice
        shapes.push_back(test::shapeOf(*test::sphereGrid(r, 10), 200));
        shapeBytes += std::size_t(shapes.back()->grid().memUsage()) + shapes.back()->nodes().size() * sizeof(SurfaceNode);
    }
    Simulation sim(shapes, std::make_shared<LinearContactLaw>(LinearLawParams{}));
    for (int i = 0; i < 15000; ++i) {  // a loose lattice: no contacts
        Body b;
        b.shape = i % 75;
        b.x = 0.012 * Eigen::Vector3d(i % 25, (i / 25) % 25, i / 625);
        sim.addBody(b);
    }
    sim.step();
    const double perBody = double(sim.memoryBytes()) / 15000;
    std::printf("75 shapes: %.1f MB (grids + nodes); 15,000 bodies add %.0f bytes each (%.2f MB), %zu contacts\n", shapeBytes / 1e6,
                perBody, sim.memoryBytes() / 1e6, sim.contacts().size());
    CHECK(sim.contacts().empty());
    CHECK(perBody < 400);                                 // state, poses, force slots: no per-body shape data
    CHECK(sim.memoryBytes() < 0.2 * double(shapeBytes));  // "little more memory than the 75 shapes"
}

TEST_CASE("damping: global damping decays a free body's velocity as exp(-c t), local damping settles a sphere on a wall", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 500);
    {
        SimulationOptions o;
        o.dt = 2e-5;
        o.globalDamping = 20;  // 1/s
        Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
        Body b;
        b.v = Eigen::Vector3d(1, 0, 0);
        b.w = Eigen::Vector3d(0, 0, 10);
        sim.addBody(b);
        sim.run(5000);  // 0.1 s: exp(-2)
        const double v = sim.bodies()[0].v.x(), w = sim.bodies()[0].w.z(), e = std::exp(-2.0);
        std::printf("global damping c = 20/s over 0.1 s: v/v0 %.6f, w/w0 %.6f (exp(-2) = %.6f)\n", v, w / 10, e);
        // The force uses the velocity at each half kick: a first-order scheme in c dt = 4e-4.
        CHECK(v == Approx(e).epsilon(5e-4));
        CHECK(w / 10 == Approx(e).epsilon(5e-4));
    }
    {
        LinearLawParams p;
        p.mode = LinearLawParams::Mode::deepest;
        SimulationOptions o;
        o.gravity = Eigen::Vector3d(0, 0, -9.81);
        o.localDamping = 0.7;
        Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);  // dt = 0.2 sqrt(m/kn)
        Body b;
        b.x = Eigen::Vector3d(0, 0, 0.0105);
        sim.addBody(b);
        sim.addWall(Wall{});
        sim.run(50000);
        const double mg = s->mass() * 9.81;
        std::printf("local damping 0.7: after %ld steps, kinetic energy %.2e J, wall force %.6f of m g\n", sim.steps(), sim.kineticEnergy(),
                    -sim.walls()[0].force.z() / mg);
        CHECK(sim.kineticEnergy() < 1e-12);  // at rest (m g h of the drop: 5e-5 J)
        CHECK(-sim.walls()[0].force.z() == Approx(mg).epsilon(1e-4));  // static: the contact carries the weight
    }
}

TEST_CASE("a contact that stiffens beyond what dt allows stops the run before the energy grows", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 2000);
    SimulationOptions o;
    // Stable for one node (the limit is 2/omega, omega^2 = kn (1/m + r^2/I)), not for the ~30 a
    // pressed sphere has.
    const double r = s->boundingRadius();
    o.dt = 0.9 * 2 / std::sqrt(4e6 * (1 / s->mass() + r * r / s->principalInertia().minCoeff()));
    Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
    Body b;
    b.x = Eigen::Vector3d(0, 0, 0.0101);
    b.v = Eigen::Vector3d(0, 0, -0.5);
    sim.addBody(b);
    sim.addWall(Wall{});
    std::string msg;
    double energy = 0;
    try {
        for (int k = 0; k < 1000; ++k) sim.step(), energy = std::max(energy, sim.kineticEnergy() + sim.elasticEnergy());
    } catch (const Error& e) {
        msg = e.what();
    }
    std::printf("stiffening contact: '%s' (energy so far %.3e J, initial %.3e J)\n", msg.c_str(), energy, 0.5 * s->mass() * 0.25);
    CHECK(msg.find("need dt <") != std::string::npos);
    CHECK(energy < 1.5 * 0.5 * s->mass() * 0.25);  // stopped before the instability added energy
}

TEST_CASE("stableTimeStep is n kn's limit for a sphere pressed by n nodes, and the bound a step checks", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(0.01), 2000);
    const double r = s->boundingRadius(), w1 = std::sqrt(4e6 * (1 / s->mass() + r * r / s->principalInertia().minCoeff()));
    auto pressed = [&](double dt) {  // a node-law sphere resting 0.15 mm into the floor
        SimulationOptions o;
        o.dt = dt;
        auto sim = std::make_unique<Simulation>(std::vector<std::shared_ptr<const Shape>>{s},
                                                std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
        Body b;
        b.x = Eigen::Vector3d(0, 0, 0.01 - 1.5e-4);
        sim->addBody(b);
        sim->addWall(Wall{});
        return sim;
    };
    auto probe = pressed(1e-3 * 2 / w1);
    probe->computeForces();
    const int nodes = probe->contacts().at(0).nodes;  // the penetrating nodes: stiffness nodes x kn
    const double limit = probe->stableTimeStep();
    std::printf("stableTimeStep: %d nodes in the floor, %.6e s against 2/(sqrt(n) omega_1) = %.6e s\n", nodes, limit,
                2 / (std::sqrt(double(nodes)) * w1));
    CHECK(nodes > 10);
    CHECK(limit == Approx(2 / (std::sqrt(double(nodes)) * w1)).epsilon(1e-12));  // node law: k = n kn exactly
    CHECK_NOTHROW(pressed(0.999 * limit)->computeForces());
    CHECK_THROWS_WITH(pressed(1.001 * limit)->computeForces(), Catch::Contains("need dt <"));
    Simulation free({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), SimulationOptions{});
    free.addBody(Body{});
    free.computeForces();
    CHECK(std::isinf(free.stableTimeStep()));  // nothing touches
}
