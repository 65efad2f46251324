// Firey abrasion (section 3.1, Eq. 3-6) against analytic solutions, at N = 50.
#include "support.h"

#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/levelset/diagnostics.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/mesh/clean_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <functional>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <tbb/global_control.h>

namespace {

using Sdf = std::function<double(const openvdb::Vec3d&)>;

/// Level set from an analytic signed distance: band values |d| < hw dx, then signed flood fill.
openvdb::FloatGrid::Ptr fromSdf(const Sdf& f, double dx, const openvdb::Vec3d& lo, const openvdb::Vec3d& hi)
{
    openvdb::initialize();
    const float bg = float(5 * dx);
    auto g = openvdb::FloatGrid::create(bg);
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = g->getAccessor();
    const openvdb::Coord a = openvdb::Coord::floor(lo / dx) - openvdb::Coord(6), b = openvdb::Coord::ceil(hi / dx) + openvdb::Coord(6);
    for (int i = a.x(); i <= b.x(); ++i)
        for (int j = a.y(); j <= b.y(); ++j)
            for (int k = a.z(); k <= b.z(); ++k) {
                const double d = f(openvdb::Vec3d(i, j, k) * dx);
                if (std::abs(d) < bg) acc.setValue(openvdb::Coord(i, j, k), float(d));
            }
    openvdb::tools::signedFloodFill(g->tree());
    return g;
}

/// Box [-h, h] rounded by r (Minkowski sum with a ball): exact SDF.
Sdf roundedBox(const openvdb::Vec3d& h, double r)
{
    return [=](const openvdb::Vec3d& p) {
        const openvdb::Vec3d q(std::abs(p.x()) - h.x(), std::abs(p.y()) - h.y(), std::abs(p.z()) - h.z());
        const openvdb::Vec3d qp(std::max(q.x(), 0.0), std::max(q.y(), 0.0), std::max(q.z(), 0.0));
        return qp.length() + std::min(std::max(q.x(), std::max(q.y(), q.z())), 0.0) - r;
    };
}

double sampleAt(const openvdb::FloatGrid& g, const openvdb::Vec3d& p)
{
    const openvdb::FloatGrid::ConstAccessor acc = g.getConstAccessor();  // outlives the sampler
    openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler> s(acc, g.transform());
    return s.wsSample(p);
}

openvdb::FloatGrid::Ptr ellipsoid(double a, double b, double c)
{
    const auto lm = test::asLoaded(test::scaled(test::icosphere(5), {a, b, c}));
    return lsgrain::makeParticle(lm, {});
}

}  // namespace

TEST_CASE("sphere: R^3 = R0^3 - 3bt and dV/dt = -4 pi b", "[abrasion]")
{
    const double R0 = 0.03, b = 2e-9;
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R0), openvdb::Vec3f(0.0011f, -0.0004f, 0.0007f),
                                                                      float(2 * R0 / 50), 5.0f);
    lsgrain::FireyOptions o;
    o.b = b;
    lsgrain::FireyFlow flow(*g, o);
    flow.advanceTo(0.10);
    const double V0 = flow.initialVolume(), V = flow.volume(), t = flow.time();
    const double rate = (V0 - V) / t;
    std::printf("sphere to 10 %%: %lld steps, rate/(4 pi b) - 1 = %+.3e, V/V_exact - 1 = %+.3e\n", (long long)flow.steps(),
                rate / (4 * M_PI * b) - 1, V / (4.0 / 3.0 * M_PI * (R0 * R0 * R0 - 3 * b * t)) - 1);
    // Acceptance: 1 %. Forward Euler at cfl 0.25 and redistancing each add ~0.1-0.4 %.
    CHECK(rate == Approx(4 * M_PI * b).epsilon(0.01));
    // Same statement as a radius law; the level-set volume of the sphere itself is exact to 1e-6.
    CHECK(V == Approx(4.0 / 3.0 * M_PI * (R0 * R0 * R0 - 3 * b * t)).epsilon(1e-3));
}

TEST_CASE("Gauss-Bonnet: convex bodies lose volume at 4 pi b", "[abrasion]")
{
    const double b = 1.0;
    SECTION("ellipsoid 3 : 2 : 1.5")
    {
        const auto g = ellipsoid(0.03, 0.02, 0.015);
        lsgrain::FireyFlow flow(*g);
        flow.advanceTo(0.05);
        const double rate = (flow.initialVolume() - flow.volume()) / flow.time();
        std::printf("ellipsoid to 5 %%: rate/(4 pi b) - 1 = %+.3e\n", rate / (4 * M_PI * b) - 1);
        CHECK(rate == Approx(4 * M_PI * b).epsilon(0.03));  // acceptance: 3 %
    }
    SECTION("rounded box")
    {
        const openvdb::Vec3d h(0.02, 0.015, 0.012);
        const double r = 0.007, dx = 0.0011;  // r = 6.4 voxels: corner-ball centres outside the moving band
        const auto g = fromSdf(roundedBox(h, r), dx, -(h + openvdb::Vec3d(r)), h + openvdb::Vec3d(r));
        lsgrain::FireyFlow flow(*g);
        flow.advanceTo(0.05);
        const double rate = (flow.initialVolume() - flow.volume()) / flow.time();
        std::printf("rounded box to 5 %%: %lld steps, rate/(4 pi b) - 1 = %+.3e\n", (long long)flow.steps(), rate / (4 * M_PI * b) - 1);
        CHECK(rate == Approx(4 * M_PI * b).epsilon(0.03));
    }
}

TEST_CASE("two merged spheres: the concave neck stays put early on", "[abrasion]")
{
    const double R = 0.02, c = 0.015, k = 0.006, dx = 2 * std::cbrt(2 * R * R * R) / 50;  // ~N = 50
    // Two spheres joined by a smooth (polynomial smooth-min, width k) concave neck: saddle points.
    const Sdf f = [=](const openvdb::Vec3d& p) {
        const double a = (p - openvdb::Vec3d(c, 0, 0)).length() - R, b = (p + openvdb::Vec3d(c, 0, 0)).length() - R;
        const double h = std::max(k - std::abs(a - b), 0.0) / k;
        return std::min(a, b) - h * h * k / 4;
    };
    auto g = fromSdf(f, dx, openvdb::Vec3d(-c - R, -R, -R), openvdb::Vec3d(c + R, R, R));
    // The neck ring lies where f = 0 in the plane x = 0: r = sqrt((R + k/4)^2 - c^2).
    const double ring = std::sqrt((R + k / 4) * (R + k / 4) - c * c);
    const openvdb::Vec3d neck(0, ring * std::cos(0.3), ring * std::sin(0.3)), pole(c + R, 0, 0);
    REQUIRE(std::abs(f(neck)) < 1e-12);
    lsgrain::FireyFlow flow(*g);
    for (int i = 0; i < 40; ++i) flow.step();
    const double dNeck = sampleAt(flow.grid(), neck) - sampleAt(*g, neck);
    const double dPole = sampleAt(flow.grid(), pole) - sampleAt(*g, pole);
    std::printf("neck moved %.4f voxels, pole %.4f voxels in 40 steps\n", dNeck / dx, dPole / dx);
    // Saddle points have K < 0: no speed (Eq. 6). Only redistancing touches them (~1e-3 voxel).
    CHECK(std::abs(dNeck) < 0.01 * dx);
    CHECK(dPole > 20 * std::abs(dNeck));
}

TEST_CASE("cube: corners round first, face centres stay put", "[abrasion]")
{
    const double h = 0.02, dx = 2 * h * std::cbrt(6 / M_PI) / 50;
    const auto g = fromSdf(roundedBox(openvdb::Vec3d(h), 0.0), dx, openvdb::Vec3d(-h), openvdb::Vec3d(h));
    lsgrain::FireyFlow flow(*g);
    for (int i = 0; i < 40; ++i) flow.step();
    auto moved = [&](const openvdb::Vec3d& p) { return (sampleAt(flow.grid(), p) - sampleAt(*g, p)) / dx; };
    const double face = moved({h, 0.1 * h, -0.2 * h}), edge = moved({h, h, 0.1 * h}), corner = moved({h, h, h});
    std::printf("cube after 40 steps (voxels): face %.4f, edge %.4f, corner %.4f\n", face, edge, corner);
    CHECK(std::abs(face) < 0.01);  // flat: K = 0
    CHECK(corner > 0.3);           // the corner carries the Gaussian curvature
    CHECK(edge > 20 * std::abs(face));
    CHECK(corner > edge);
}

TEST_CASE("ellipsoid: F and E rise monotonically towards 1", "[abrasion]")
{
    const auto g = ellipsoid(0.04, 0.02, 0.01);
    lsgrain::AbrasionOptions o;
    o.levelsPct = {5, 10, 20};
    const auto levels = lsgrain::abradeToLevels(*g, o);
    double F = 0, E = 0;
    for (const auto& lv : levels) {
        const auto r = lsgrain::measureLevelSet(*lv.grid, 2700);
        std::printf("ellipsoid at %4.1f %%: F %.4f E %.4f\n", lv.massLossPct, r.indices.flakiness, r.indices.elongation);
        CHECK(r.indices.flakiness > F);
        CHECK(r.indices.elongation > E);
        CHECK(r.indices.flakiness < 1.0);
        CHECK(r.indices.elongation < 1.0);
        F = r.indices.flakiness;
        E = r.indices.elongation;
    }
}

TEST_CASE("the shape at a mass loss depends neither on b, the CFL factor nor the redistancing interval", "[abrasion]")
{
    const auto g = ellipsoid(0.03, 0.02, 0.015);
    auto shapeAt = [&](double b, double cfl, double distance, int every) {
        lsgrain::FireyOptions o;
        o.b = b;
        o.cfl = cfl;
        o.redistanceVoxels = distance;
        o.redistanceEvery = every;
        lsgrain::FireyFlow f(*g, o);
        f.advanceTo(0.10);
        return f.snapshot();
    };
    const lsgrain::FireyOptions d;  // defaults
    const auto ref = shapeAt(1.0, d.cfl, d.redistanceVoxels, d.redistanceEvery);
    const double V = lsgrain::massProperties(*ref, 1.0).volume;
    auto diff = [&](const openvdb::FloatGrid& x) { return lsgrain::symmetricDifferenceVolume(*ref, x) / V; };
    const double db = diff(*shapeAt(10.0, d.cfl, d.redistanceVoxels, d.redistanceEvery));
    const double dc = diff(*shapeAt(1.0, d.cfl / 2, d.redistanceVoxels, d.redistanceEvery));
    const double dr = diff(*shapeAt(1.0, d.cfl, d.redistanceVoxels / 4, 10));
    std::printf("symmetric difference at 10 %%: b x10 %.2e, cfl /2 %.2e, redistance 4x as often and every 10 steps %.2e (of V)\n",
                db, dc, dr);
    CHECK(db < 1e-4);   // dt scales with 1/b: the same steps up to rounding
    CHECK(dc < 5e-3);   // the benchmark's agreement limit (0.5 %)
    CHECK(dr < 5e-3);
}

TEST_CASE("speed extension keeps a distance field between redistancings", "[abrasion]")
{
    // Offsets of a sphere move at b/(R+d)^2 with their own curvature, at b/R^2 with the foot
    // point's (extendSpeed): only the latter keeps |grad phi| = 1 (docs/abrasion.md).
    const double R0 = 0.03;
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R0), openvdb::Vec3f(0.0011f, -0.0004f, 0.0007f),
                                                                      float(2 * R0 / 50), 5.0f);
    auto gradientError = [&](bool extend) {
        lsgrain::FireyOptions o;
        o.extendSpeed = extend;
        o.redistanceVoxels = 0.5;
        o.redistanceEvery = 100000;  // never within the run below
        o.cfl = 0.5;
        lsgrain::FireyFlow f(*g, o);
        for (int i = 0; i < 40; ++i) f.step();  // the surface moves ~0.4 voxel
        REQUIRE(f.redistancings() == 0);
        // mean | |grad phi| - 1 | where central differences stay on the plateau (|phi| <= 2 voxels)
        const double dx = g->voxelSize()[0];
        auto acc = f.grid().getConstAccessor();
        double sum = 0;
        int n = 0;
        for (auto it = f.grid().cbeginValueOn(); it; ++it) {
            if (std::abs(*it) > 2 * dx) continue;
            const openvdb::Coord c = it.getCoord();
            double g2 = 0;
            for (int a = 0; a < 3; ++a) {
                openvdb::Coord e(0, 0, 0);
                e[a] = 1;
                const double d = (acc.getValue(c + e) - acc.getValue(c - e)) / (2 * dx);
                g2 += d * d;
            }
            sum += std::abs(std::sqrt(g2) - 1.0);
            ++n;
        }
        return sum / n;
    };
    const double with = gradientError(true), without = gradientError(false);
    std::printf("sphere, 40 steps without redistancing: mean ||grad phi| - 1| %.2e with speed extension, %.2e without\n",
                with, without);
    CHECK(with < 0.5 * without);  // the extension removes the offset-speed drift
}

TEST_CASE("abrasion is bit-identical for 1 and 2 threads", "[abrasion]")
{
    const auto g = ellipsoid(0.03, 0.02, 0.015);
    auto run = [&](int threads) {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
        lsgrain::FireyFlow f(*g);
        for (int i = 0; i < 25; ++i) f.step();
        return f.snapshot();
    };
    const auto a = run(1), b = run(2);
    CHECK(lsgrain::symmetricDifferenceVolume(*a, *b) == 0.0);
    bool same = a->tree().activeVoxelCount() == b->tree().activeVoxelCount();
    auto acc = b->getConstAccessor();
    for (auto it = a->cbeginValueOn(); it && same; ++it) same = (*it == acc.getValue(it.getCoord()));
    CHECK(same);
}

TEST_CASE("bad abrasion options are refused", "[abrasion]")
{
    CHECK_THROWS_WITH(lsgrain::validateLevels({0.0, 5}), Catch::Contains("outside (0, 100)"));
    CHECK_THROWS_WITH(lsgrain::validateLevels({5, 100}), Catch::Contains("outside (0, 100)"));
    CHECK_THROWS_WITH(lsgrain::validateLevels({10, 5}), Catch::Contains("increase strictly"));
    CHECK_THROWS_WITH(lsgrain::validateLevels({5, 5}), Catch::Contains("increase strictly"));
    CHECK_THROWS(lsgrain::validateLevels({}));
    lsgrain::FireyOptions o;
    o.cfl = 0.9;
    CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("CFL"));
    o = {};
    o.b = -1;
    CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("b must be positive"));
    CHECK(lsgrain::levelName(2.5) == "A02.5");
    CHECK(lsgrain::levelName(30) == "A30.0");
}
