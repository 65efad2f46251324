// Level-set splitting (breakage/split_level_set.h, fragment_body.h) against analytic solids: a
// sphere through its centre (two hemispheres), a cube off-centre (two boxes), a dumbbell through its
// neck (two bodies), a U through both prongs (three), a cap below the smallest piece (fines), and
// the pieces' rigid motion (momentum kept). The level sets are built here from exact signed
// distances (band half-width 3 voxels, as OpenVDB's own spheres).
#include "lsgrain/breakage/fragment_body.h"
#include "lsgrain/breakage/split_level_set.h"
#include "lsgrain/error.h"
#include "lsgrain/levelset/grid_mass.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace lsgrain;
using Eigen::Vector3d;

namespace {

using Sdf = std::function<double(const Vector3d&)>;

/// A level set of `f` (m) on voxels of h (m) over [lo, hi], band half-width 3 voxels.
openvdb::FloatGrid::Ptr gridOf(const Sdf& f, double h, const Vector3d& lo, const Vector3d& hi)
{
    const float w = float(3 * h);
    auto g = openvdb::FloatGrid::create(w);
    g->setTransform(openvdb::math::Transform::createLinearTransform(h));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    g->setName("solid");
    auto acc = g->getAccessor();
    for (int i = int(std::floor(lo.x() / h)) - 4; i <= int(std::ceil(hi.x() / h)) + 4; ++i)
        for (int j = int(std::floor(lo.y() / h)) - 4; j <= int(std::ceil(hi.y() / h)) + 4; ++j)
            for (int k = int(std::floor(lo.z() / h)) - 4; k <= int(std::ceil(hi.z() / h)) + 4; ++k) {
                const double v = f(Vector3d(i, j, k) * h);
                if (v >= w) continue;
                if (v > -w) acc.setValueOn(openvdb::Coord(i, j, k), float(v));
                else acc.setValueOff(openvdb::Coord(i, j, k), -w);
            }
    return g;
}

double box(const Vector3d& x, const Vector3d& c, const Vector3d& half)
{
    const Vector3d q = (x - c).cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double relErr(double a, double b) { return std::abs(a / b - 1); }

}  // namespace

TEST_CASE("a sphere split through its centre gives two hemispheres", "[breakage]")
{
    const double r = 0.025, rho = 2700;
    for (const int perD : {30, 50}) {
        const double h = 2 * r / perD;
        const auto g = gridOf([&](const Vector3d& x) { return x.norm() - r; }, h, Vector3d::Constant(-r), Vector3d::Constant(r));
        const MassProperties whole = massProperties(*g, rho);
        const auto t0 = std::chrono::steady_clock::now();
        const SplitResult s = splitLevelSet(*g, Vector3d::Zero(), Vector3d(0, 0, 1), rho);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        REQUIRE(s.pieces.size() == 2);
        CHECK(s.finesCount == 0);
        const double V = 2.0 / 3.0 * M_PI * r * r * r, m = rho * V;
        double sumV = 0;
        for (const SplitPiece& p : s.pieces) {
            const MassProperties& mp = p.mass;
            sumV += mp.volume;
            // the acceptance's 1 % at 50 voxels per D (2 % at 30: the Heaviside's smoothing of the
            // new rim scales with the voxel)
            const double tol = perD >= 50 ? 0.01 : 0.02;
            CHECK(relErr(mp.volume, V) < tol);
            CHECK(std::abs(mp.centroid.z() - p.side * 3 * r / 8) < tol * r);
            CHECK(std::abs(mp.centroid.x()) < 1e-3 * r);
            CHECK(relErr(mp.inertia(2, 2), 0.4 * m * r * r) < tol);          // about the axis: 2/5 m r^2
            CHECK(relErr(mp.inertia(0, 0), 83.0 / 320.0 * m * r * r) < tol);  // across it, about the centroid
            CHECK(relErr(mp.inertia(1, 1), 83.0 / 320.0 * m * r * r) < tol);
        }
        CHECK(s.pieces[0].side == -1);
        CHECK(s.pieces[1].side == 1);
        std::printf("sphere, %d voxels per D: hemispheres %.4f / %.4f of 2/3 pi r^3, sum %.5f of the whole grid's volume, split %.1f ms\n",
                    perD, s.pieces[0].mass.volume / V, s.pieces[1].mass.volume / V, sumV / whole.volume, ms);
        CHECK(relErr(sumV, whole.volume) < (perD >= 50 ? 0.005 : 0.01));  // mass conserved to the grid's accuracy
    }
}

TEST_CASE("a cube split off-centre gives the two analytic boxes", "[breakage]")
{
    const double a = 0.04, cut = 0.007, h = 0.001, rho = 2000;
    const Vector3d half = Vector3d::Constant(a / 2);
    const auto g = gridOf([&](const Vector3d& x) { return box(x, Vector3d::Zero(), half); }, h, -half, half);
    const SplitResult s = splitLevelSet(*g, Vector3d(cut, 0, 0), Vector3d(2, 0, 0), rho);  // a normal of length 2: normalised
    REQUIRE(s.pieces.size() == 2);
    // the grid's own accuracy on a box: the uncut cube against its analytic moments
    const MassProperties whole = massProperties(*g, rho);
    const double wholeErr = relErr(whole.inertia(0, 0), rho * a * a * a * (a * a + a * a) / 12);
    std::printf("cube, 40 voxels: volume error %.4f, inertia error %.4f (whole); pieces %.4f, %.4f of a^2 L\n", relErr(whole.volume, a * a * a), wholeErr,
                s.pieces[0].mass.volume / (a * a * (cut + a / 2)), s.pieces[1].mass.volume / (a * a * (a / 2 - cut)));
    const double L[2] = {cut + a / 2, a / 2 - cut}, xc[2] = {(cut - a / 2) / 2, (cut + a / 2) / 2};
    for (int n = 0; n < 2; ++n) {
        const MassProperties& mp = s.pieces[std::size_t(n)].mass;
        const double V = a * a * L[n], m = rho * V;
        CHECK(relErr(mp.volume, V) < 0.01);  // edges and corners smoothed by the Heaviside: < 1 % at 40 voxels
        CHECK(std::abs(mp.centroid.x() - xc[n]) < 0.1 * h);
        // moments weigh the smoothed edges and corners more: as the whole cube's error, + 0.5 %
        CHECK(relErr(mp.inertia(0, 0), m * (a * a + a * a) / 12) < wholeErr + 0.005);
        CHECK(relErr(mp.inertia(1, 1), m * (L[n] * L[n] + a * a) / 12) < wholeErr + 0.005);
        CHECK(std::abs(mp.inertia(0, 1)) < 1e-3 * mp.inertia(0, 0));
    }
    CHECK(s.pieces[0].mass.volume > s.pieces[1].mass.volume);  // side -n first: the larger box
}

TEST_CASE("a dumbbell split through its neck gives two bodies; a U through its prongs gives three", "[breakage]")
{
    const double h = 0.001;
    const Sdf dumbbell = [](const Vector3d& x) {
        const double s1 = (x - Vector3d(-0.025, 0, 0)).norm() - 0.015, s2 = (x - Vector3d(0.025, 0, 0)).norm() - 0.015;
        const double neck = std::max(std::hypot(x.y(), x.z()) - 0.005, std::abs(x.x()) - 0.025);
        return std::min({s1, s2, neck});
    };
    const auto d = gridOf(dumbbell, h, Vector3d(-0.04, -0.015, -0.015), Vector3d(0.04, 0.015, 0.015));
    const SplitResult sd = splitLevelSet(*d, Vector3d::Zero(), Vector3d(1, 0, 0), 2700);
    REQUIRE(sd.pieces.size() == 2);
    CHECK(sd.pieces[0].side == -1);
    CHECK(sd.pieces[1].side == 1);
    CHECK(relErr(sd.pieces[0].mass.volume, sd.pieces[1].mass.volume) < 0.005);  // mirror images
    CHECK(sd.pieces[0].mass.centroid.x() < -0.015);

    // a base 60 x 20 x 20 mm and two prongs 20 x 20 x 40 mm on it (reaching 10 mm into it: a min of
    // boxes that only touched would be 0, not inside, on the shared face)
    const Sdf u = [](const Vector3d& x) {
        return std::min({box(x, Vector3d(0, 0, -0.02), Vector3d(0.03, 0.01, 0.01)), box(x, Vector3d(-0.02, 0, 0.005), Vector3d(0.01, 0.01, 0.025)),
                         box(x, Vector3d(0.02, 0, 0.005), Vector3d(0.01, 0.01, 0.025))});
    };
    const auto ug = gridOf(u, h, Vector3d(-0.03, -0.01, -0.03), Vector3d(0.03, 0.01, 0.03));
    const SplitResult su = splitLevelSet(*ug, Vector3d(0, 0, 0.005), Vector3d(0, 0, -1), 2700);  // -n: z > 5 mm
    REQUIRE(su.pieces.size() == 3);
    CHECK(su.pieces[0].side == -1);
    CHECK(su.pieces[1].side == -1);
    CHECK(su.pieces[2].side == 1);
    for (int n = 0; n < 2; ++n) {
        CHECK(relErr(su.pieces[std::size_t(n)].mass.volume, 0.02 * 0.02 * 0.025) < 0.01);  // each prong's top
        CHECK(std::abs(su.pieces[std::size_t(n)].mass.centroid.z() - 0.0175) < 0.2 * h);
    }
    CHECK(su.pieces[0].mass.centroid.x() < 0);  // equal volumes: ordered by centroid
    CHECK(su.pieces[1].mass.centroid.x() > 0);
    // the base has twelve edges and two concave ones (min of boxes): 2 %; the pieces sum to the whole
    const double base = 0.06 * 0.02 * 0.02 + 2 * 0.02 * 0.02 * 0.015;
    CHECK(relErr(su.pieces[2].mass.volume, base) < 0.02);
    const double sum = su.pieces[0].mass.volume + su.pieces[1].mass.volume + su.pieces[2].mass.volume;
    CHECK(relErr(sum, massProperties(*ug, 2700).volume) < 0.005);
}

TEST_CASE("a piece below the smallest kept is reported as fines", "[breakage]")
{
    const double r = 0.01, h = 0.0005, rho = 2700;
    const auto g = gridOf([&](const Vector3d& x) { return x.norm() - r; }, h, Vector3d::Constant(-r), Vector3d::Constant(r));
    const double capHeight = 4 * h, zc = r - capHeight;
    const double cap = M_PI * capHeight * capHeight * (3 * r - capHeight) / 3;  // 938 voxels
    const SplitResult s = splitLevelSet(*g, Vector3d(0, 0, zc), Vector3d(0, 0, 1), rho, 2000);
    REQUIRE(s.pieces.size() == 1);
    CHECK(s.finesCount == 1);
    CHECK(relErr(s.finesVolume, cap) < 0.1);  // a cap 4 voxels high, its rim smoothed over 3 (the Heaviside's 2 eps)
    CHECK(relErr(s.pieces[0].mass.volume + s.finesVolume, massProperties(*g, rho).volume) < 0.01);
    CHECK_THROWS_AS(splitLevelSet(*g, Vector3d::Zero(), Vector3d::Zero(), rho), Error);
    CHECK_THROWS_AS(splitLevelSet(*g, Vector3d::Zero(), Vector3d(0, 0, 1), 0), Error);
    auto fog = g->deepCopy();
    fog->setGridClass(openvdb::GRID_FOG_VOLUME);
    CHECK_THROWS_AS(splitLevelSet(*fog, Vector3d::Zero(), Vector3d(0, 0, 1), rho), Error);
}

TEST_CASE("the pieces move with the parent's rigid motion: momentum kept", "[breakage]")
{
    const double h = 0.001, rho = 2700;
    const Vector3d half(0.02, 0.012, 0.008);
    const auto g = gridOf([&](const Vector3d& x) { return box(x, Vector3d(0.003, -0.002, 0.001), half); }, h, -half * 1.3, half * 1.3);
    ShapeOptions so;
    so.density = rho, so.nodes = 400;
    const Shape parent = Shape::fromLevelSet(*g, so);
    Body b;
    b.x = Vector3d(0.5, -0.2, 0.1);
    b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
    b.v = Vector3d(0.3, -0.1, 0.05);
    b.w = Vector3d(1.5, -2.0, 0.5);
    const SplitResult s = splitLevelSet(*g, Vector3d(0.008, 0, 0), Vector3d(1, 0.3, 0), rho);
    REQUIRE(s.pieces.size() == 2);
    Vector3d P = Vector3d::Zero(), X = Vector3d::Zero();
    double M = 0;
    for (std::size_t n = 0; n < s.pieces.size(); ++n) {
        const Shape piece = Shape::fromLevelSet(*s.pieces[n].grid, so);
        const Body f = fragmentBody(b, parent, piece, int(n) + 1);
        CHECK(f.shape == int(n) + 1);
        CHECK((f.w - b.w).norm() == 0.0);
        // a point of the piece's grid lands where the parent puts it
        const Vector3d g0 = piece.centre() + piece.rotation() * Vector3d(0.001, 0.002, -0.001);
        const Vector3d viaPiece = f.x + f.q.toRotationMatrix() * Vector3d(0.001, 0.002, -0.001);
        const Vector3d viaParent = b.x + b.q.toRotationMatrix() * parent.rotation().transpose() * (g0 - parent.centre());
        CHECK((viaPiece - viaParent).norm() < 1e-12);
        P += piece.mass() * f.v, X += piece.mass() * f.x, M += piece.mass();
    }
    CHECK(relErr(M, parent.mass()) < 0.01);                           // mass to the grid's accuracy
    CHECK((X / M - b.x).norm() < 0.05 * h);                           // the centre of mass stays
    CHECK((P - parent.mass() * b.v).norm() < 0.01 * parent.mass() * b.v.norm());  // momentum to the mass accuracy
}
