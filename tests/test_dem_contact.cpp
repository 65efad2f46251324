// LS-DEM contact mechanics (dem/contact_geometry, dem/contact_law, dem/simulation) against
// analytic solutions: impacts, the static sphere-plate force, friction on a slope, conservation.
#include "dem_support.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace lsgrain;
using Mode = LinearLawParams::Mode;

namespace {

constexpr double R = 0.01;  // m

struct Impact {
    double restitution = 0, duration = 0, maxDepth = 0;
};

/// Sphere hitting the wall z = 0 head-on at v0 (m/s), no gravity: e = v_out / v_in and the time
/// with a penetrating node.
Impact sphereOnWall(const std::shared_ptr<const Shape>& s, const LinearLawParams& p, double v0, double dt)
{
    SimulationOptions o;
    o.dt = dt;
    Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
    Body b;
    b.x = Eigen::Vector3d(0, 0, R + 1e-5);
    b.v = Eigen::Vector3d(0, 0, -v0);
    sim.addBody(b);
    Wall w;
    sim.addWall(w);
    Impact r;
    long inContact = 0;
    bool started = false;
    for (long k = 0; k < 2000000; ++k) {
        sim.step();
        const bool touching = !sim.contacts().empty();
        started |= touching;
        inContact += touching;
        if (touching) r.maxDepth = std::max(r.maxDepth, sim.contacts()[0].overlap);
        if (started && !touching) break;
    }
    r.duration = double(inContact) * dt;
    r.restitution = sim.bodies()[0].v.z() / v0;
    return r;
}

/// Independent 1-D model of the same impact, m h'' = -F(h, h'), by RK4 (1e-4 of the time scale per
/// step), where the law is F = K h^q with damping 2 zeta sqrt(m dF/dh) h'; `pull`: the dashpot may
/// pull until h = 0, else the contact ends when F reaches 0.
Impact oneDimensional(double m, double K, double q, double zeta, double v0, bool pull)
{
    const double hs = std::pow(m * v0 * v0 / K, 1 / (q + 1)), dt = 1e-4 * hs / v0;
    auto acc = [&](double h, double v) {
        if (h <= 0) return 0.0;
        const double kt = q * K * std::pow(h, q - 1), f = K * std::pow(h, q) + 2 * zeta * std::sqrt(m * kt) * v;
        return -(pull ? f : std::max(f, 0.0)) / m;
    };
    double h = 0, v = v0, t = 0, hMax = 0;
    do {
        const double k1h = v, k1v = acc(h, v), k2h = v + 0.5 * dt * k1v, k2v = acc(h + 0.5 * dt * k1h, v + 0.5 * dt * k1v);
        const double k3h = v + 0.5 * dt * k2v, k3v = acc(h + 0.5 * dt * k2h, v + 0.5 * dt * k2v);
        const double k4h = v + dt * k3v, k4v = acc(h + dt * k3h, v + dt * k3v);
        h += dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        t += dt;
        hMax = std::max(hMax, h);
    } while (h > 0 && (pull || acc(h, v) != 0));
    return {-v / v0, t, hMax};
}

}  // namespace

TEST_CASE("sphere on a wall, linear (deepest-node) law: restitution and duration of a spring-dashpot", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(R), 2000);
    for (const double zeta : {0.05, 0.2, 0.5}) {
        LinearLawParams p;
        p.mode = Mode::deepest;
        p.dampingRatio = zeta;
        const double wn = std::sqrt(p.kn / s->mass()), wd = wn * std::sqrt(1 - zeta * zeta);
        const double e = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), T = M_PI / wd;
        const Impact r = sphereOnWall(s, p, 1.0, T / 2000);
        std::printf("deepest law, zeta %.2f: e %.4f (formula %.4f), duration %.4e s (pi/w_d %.4e)\n", zeta, r.restitution, e,
                    r.duration, T);
        CHECK(r.restitution == Approx(e).epsilon(0.02));  // the acceptance tolerance
        CHECK(r.duration == Approx(T).epsilon(0.02));
        // Without attraction the contact ends when k d + c d' = 0: checked against the 1-D model.
        p.noAttraction = true;
        const Impact c = sphereOnWall(s, p, 1.0, T / 2000), ode = oneDimensional(s->mass(), p.kn, 1, zeta, 1.0, false);
        std::printf("deepest law, no attraction, zeta %.2f: e %.4f (1-D %.4f), force duration %.4e s (1-D %.4e)\n", zeta,
                    c.restitution, ode.restitution, c.duration, ode.duration);
        CHECK(c.restitution == Approx(ode.restitution).epsilon(0.005));  // 1/2000 of a period per step
        CHECK(c.restitution >= r.restitution);
    }
}

namespace {

/// Static vertical force on a sphere whose lowest point is h below the wall z = 0 (no motion).
double sphereOnPlateForce(const std::shared_ptr<const Shape>& s, const LinearLawParams& p, double h, const Eigen::Quaterniond& q)
{
    SimulationOptions o;
    o.dt = 1e-9;
    o.initialOverlap = 0.5;
    Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
    Body b;
    b.x = Eigen::Vector3d(0, 0, R - h);
    b.q = q;
    sim.addBody(b);
    sim.addWall(Wall{});
    sim.computeForces();
    return sim.force(0).z();
}

}  // namespace

TEST_CASE("sphere-plate static force: traction mode gives k pi R h^2 for any node count, node mode scales with it", "[dem]")
{
    const auto grid = test::sphereGrid(R);
    LinearLawParams tr;
    tr.mode = Mode::traction;
    tr.knArea = 1e11;
    const LinearLawParams nd;  // node mode, kn = 4e6 N/m
    for (const int nodes : {500, 1000, 2000, 4000, 8000}) {
        const auto s = test::shapeOf(*grid, nodes);
        for (const double h : {0.05 * R, 0.1 * R, 0.2 * R}) {
            const double exact = tr.knArea * M_PI * R * h * h;
            double worst = 0, nodeMean = 0;
            for (unsigned k = 0; k < 4; ++k) {
                const Eigen::Quaterniond q(Eigen::AngleAxisd(0.9 * k, Eigen::Vector3d(1, 2, 3 - double(k)).normalized()));
                const double F = sphereOnPlateForce(s, tr, h, q);
                worst = std::max(worst, std::abs(F / exact - 1));
                // node mode: kn per node, n / (4 pi R^2) nodes per area: F = kn n/(4 pi R^2) pi R h^2
                nodeMean += sphereOnPlateForce(s, nd, h, q) / (nd.kn * double(s->nodes().size()) / (4 * M_PI * R * R) * M_PI * R * h * h) / 4;
            }
            std::printf("sphere-plate h = %.2f R, %zu nodes: traction worst |F/(k pi R h^2) - 1| %.4f over 4 orientations; node mode F = "
                        "%.4f x kn (n/4piR^2) pi R h^2 = %.4e N at kn %.0e N/m\n",
                        h / R, s->nodes().size(), worst, nodeMean, nodeMean * nd.kn * double(s->nodes().size()) / (4 * R) * h * h, nd.kn);
            // The node sum is a quadrature of the pressure over the cap with the nodes' Voronoi areas; its
            // error is the rim's, ~ (node spacing / cap radius)^2: within 2 % once the cap holds ~50
            // nodes (h = 0.2 R at 500 nodes: 10 % of the surface), up to 3 % at 25 nodes.
            if (h > 0.15 * R) CHECK(worst < 0.02);  // the acceptance tolerance
            if (h > 0.15 * R) CHECK(nodeMean == Approx(1).epsilon(0.03));  // node mode's force grows with the node count
        }
    }
}

TEST_CASE("sphere on a wall, node and traction modes: the requested restitution, and the duration of the F ~ h^2 contact", "[dem]")
{
    const auto grid = test::sphereGrid(R);
    for (const Mode mode : {Mode::traction, Mode::node}) {
        const auto s = test::shapeOf(*grid, mode == Mode::node ? 8000 : 2000);
        LinearLawParams p;
        p.mode = mode;
        p.kn = 2e3;  // N/m per node: overlaps of ~2 % of R, as for the traction case
        p.knArea = 1e10;
        p.restitution = 0.5;
        const LinearContactLaw law(p);
        const double zeta = law.params().dampingRatio;
        // F = K h^2 on a sphere: K = k_area pi R, or kn (n / 4 pi R^2) pi R in node mode.
        const double K = mode == Mode::traction ? p.knArea * M_PI * R : p.kn * double(s->nodes().size()) / (4 * R);
        for (const double v0 : {0.5, 2.0}) {
            const Impact ode = oneDimensional(s->mass(), K, 2, zeta, v0, true);
            const Impact r = sphereOnWall(s, p, v0, ode.duration / 2000);
            std::printf("%s mode, %zu nodes, e = 0.5 asked (zeta %.4f; the linear formula would give %.4f): v0 %.1f m/s: e %.4f (1-D K h^2 "
                        "model %.4f), duration %.4e s (1-D %.4e), max overlap %.2e m (1-D %.2e)\n",
                        mode == Mode::node ? "node" : "traction", s->nodes().size(), zeta, std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)),
                        v0, r.restitution, ode.restitution, r.duration, ode.duration, r.maxDepth, ode.maxDepth);
            // The calibration is the library's, the 1-D model the test's own: they agree to RK4 error.
            CHECK(ode.restitution == Approx(0.5).epsilon(1e-3));
            // traction: the static force is within 2 % (test above), so e and the duration are too.
            CHECK(r.restitution == Approx(0.5).epsilon(0.02));  // the acceptance tolerance
            CHECK(r.duration == Approx(ode.duration).epsilon(0.02));
        }
    }
}

namespace {

struct Momenta {
    Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
    double scaleP = 0, scaleL = 0;
};

Momenta momenta(const Simulation& sim)
{
    Momenta m;
    for (const Body& b : sim.bodies()) {
        const Shape& s = sim.shape(b.shape);
        const Eigen::Vector3d p = s.mass() * b.v, l = b.x.cross(p) + angularMomentum(b, s.principalInertia());
        m.P += p, m.L += l;
        m.scaleP += p.norm(), m.scaleL += l.norm();
    }
    return m;
}

}  // namespace

TEST_CASE("two spheres head-on and oblique: linear and angular momentum conserved", "[dem]")
{
    const auto s = test::shapeOf(*test::sphereGrid(R), 2000);
    for (const double offset : {0.0, 0.6 * R}) {
        for (const Mode mode : {Mode::node, Mode::deepest}) {
          for (const bool both : {true, false}) {
            LinearLawParams p;
            p.mode = mode;
            p.dampingRatio = 0.1;
            SimulationOptions o;
            o.bothDirections = both;
            o.dt = 2e-7;
            o.friction = 0.5;
            Simulation sim({s}, std::make_shared<LinearContactLaw>(p), o);
            Body a, b;
            a.x = Eigen::Vector3d(-R - 2e-5, 0, 0), a.v = Eigen::Vector3d(1.0, 0.05, 0), a.w = Eigen::Vector3d(3, -20, 7);
            b.x = Eigen::Vector3d(R + 2e-5, offset, 0.1 * offset), b.v = Eigen::Vector3d(-0.4, 0, 0.02), b.w = Eigen::Vector3d(-5, 1, 11);
            b.q = Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0, 0.6, 0.8)));
            sim.addBody(a);
            sim.addBody(b);
            const Momenta m0 = momenta(sim);
            long touching = 0;
            for (int k = 0; k < 20000 && !(touching > 0 && sim.contacts().empty()); ++k) sim.step(), touching += !sim.contacts().empty();
            const Momenta m1 = momenta(sim);
            const double dP = (m1.P - m0.P).norm() / m0.scaleP, dL = (m1.L - m0.L).norm() / m0.scaleL;
            std::printf("two spheres, offset %.1f R, %s mode, %s: %ld steps in contact, |dP|/sum|p| %.1e, |dL|/sum|l| %.1e, v_a %.3f %.3f %.3f\n",
                        offset / R, mode == Mode::node ? "node" : "deepest", both ? "both directions" : "one direction", touching, dP, dL, sim.bodies()[0].v.x(),
                        sim.bodies()[0].v.y(), sim.bodies()[0].v.z());
            REQUIRE(touching > 100);
            CHECK(sim.contacts().empty());  // they separated
            CHECK(dP < 1e-10);  // equal and opposite forces, moments about one point: rounding only
            CHECK(dL < 1e-10);
          }
        }
    }
}
