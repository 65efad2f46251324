// Micromechanics (paper section 5): fabric tensors and anisotropies on a synthetic contact set with
// known distributions, the subnetwork stress partition (Eq. 8-10), friction mobilization, and the
// contact snapshot format (round trip, other version, truncation).
#include "lsgrain/error.h"
#include "lsgrain/micro/analyze_run.h"
#include "lsgrain/micro/contact_snapshot.h"
#include "lsgrain/micro/fabric.h"
#include "lsgrain/micro/friction_mobilization.h"
#include "lsgrain/micro/micro_measures.h"
#include "lsgrain/micro/subnetworks.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

Eigen::Matrix3d axisymmetric(double a, const Eigen::Matrix3d& R)  // deviatoric, a along R's z
{
    return R * Eigen::Vector3d(-a / 2, -a / 2, a).asDiagonal() * R.transpose();
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng)
{
    std::normal_distribution<double> g;
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    return v.normalized();
}

/// Contacts whose normals follow E(n) = (1 + Ac:nn)/4pi (rejection sampling) and whose forces
/// follow g_n = g0 (1 + An:nn), g_t = g0 (At n - (At:nn) n), with branch l = ell n (spheres).
ContactSnapshot syntheticFabric(const Eigen::Matrix3d& Ac, const Eigen::Matrix3d& An, const Eigen::Matrix3d& At, double g0, double ell, int n)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    ContactSnapshot s;
    s.box = {0.5, 0.4, 0.6}, s.bodies = 2, s.stage = 1, s.eps1 = 0.5;
    while (int(s.contacts.size()) < n) {
        const Eigen::Vector3d v = randomUnit(rng);
        if (u(rng) * 2.0 > 1 + v.dot(Ac * v)) continue;  // 1 + Ac:nn <= 2 for the tensors used
        ContactSample c;
        c.a = 0, c.b = 1, c.normal = v;
        const double fn = g0 * (1 + v.dot(An * v)) / ell;
        c.fn = fn * v, c.ft = g0 * (At * v - v.dot(At * v) * v) / ell;
        c.point = Eigen::Vector3d::Zero(), c.ra = -0.5 * ell * v, c.rb = 0.5 * ell * v, c.branch = -ell * v;
        s.contacts.push_back(c);
    }
    return s;
}

Eigen::Matrix3d directStress(const ContactSnapshot& s)  // Eq. 7 from the records: (1/V) sum f (x) (x_a - x_b)
{
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (const auto& c : s.contacts)
        if (c.b >= 0) m += (c.fn + c.ft) * ((c.point - c.ra) - (c.point - c.rb)).transpose();
    return m / s.volume();
}

}  // namespace

TEST_CASE("fabric: anisotropy tensors and Eq. 11 on contacts with prescribed distributions", "[micro]")
{
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
    const Eigen::Matrix3d Ac = axisymmetric(0.6, R), An = axisymmetric(0.5, R), At = axisymmetric(0.3, R);
    const double g0 = 2.0, ell = 0.02;
    const int n = 200000;
    const ContactSnapshot s = syntheticFabric(Ac, An, At, g0, ell, n);
    const Anisotropy a = anisotropy(s);
    // Sampling error: a mean of nn over N contacts has a spread ~0.3/sqrt(N) ~ 7e-4 per
    // component, x 7.5 in A_c: 0.02 is ~4 standard deviations.
    CHECK((a.Ac - Ac).cwiseAbs().maxCoeff() < 0.02);
    CHECK((a.An - An).cwiseAbs().maxCoeff() < 0.02);
    CHECK((a.At - At).cwiseAbs().maxCoeff() < 0.02);
    CHECK(a.g0 == Approx(g0).epsilon(0.01));  // mean of g_n over E: g0 to sampling error
    // Every branch has length ell; l0 and A_l carry the sampling error of the 1/E weights only.
    CHECK(a.l0 == Approx(ell).epsilon(1e-3));
    CHECK(a.Al.cwiseAbs().maxCoeff() < 0.01);
    // For axisymmetric tensors abar = A_1 - A_3 = 1.5 a.
    CHECK(a.abar_c == Approx(0.9).margin(0.03));
    CHECK(a.abar_n == Approx(0.75).margin(0.03));
    CHECK(a.abar_t == Approx(0.45).margin(0.03));
    // The second-order stress (with the product terms C) against the direct sum of f (x) l: the
    // prescribed distributions are exactly second order, so only sampling error remains.
    const Eigen::Matrix3d sigma = directStress(s), sym = 0.5 * (sigma + sigma.transpose());
    const Eigen::Matrix3d model = double(n) * g0 / (3 * s.volume()) *
                                  (Eigen::Matrix3d::Identity() + 0.4 * (Ac + An) + 0.6 * At +
                                   2.0 / 35 * (((Ac.array() * (An - At).array()).sum()) * Eigen::Matrix3d::Identity() + 2 * (Ac * An + An * Ac) +
                                               1.5 * (Ac * At + At * Ac)));
    const double p = sym.trace() / 3;
    std::printf("fabric: |sigma - second-order model| / p = %.2e; q/p %.4f, a_c %.4f a_n %.4f a_t %.4f a_cf %.4f a_s %.1e, sum %.4f\n",
                (sym - model).cwiseAbs().maxCoeff() / p, a.qOverP, a.a_c, a.a_n, a.a_t, a.a_cf, a.a_s, a.sum());
    CHECK((sym - model).cwiseAbs().maxCoeff() / p < 0.01);
    CHECK(std::abs(a.a_s) < 1e-12);                  // branches along the normals: no shape term
    // Eq. 11: exact for second-order distributions; what remains is the sampled set's own
    // higher harmonics (~1/sqrt(N) relative to the anisotropies): 0.5 %.
    CHECK(a.sum() == Approx(a.qOverP).epsilon(0.005));
    CHECK(a.a_cf != Approx(0).margin(0.01));         // the product term matters at these anisotropies
    // Without the product term the classic 2/5 (a_c + a_n + 3/2 a_t) misses by more than a_cf.
    CHECK(std::abs(a.a_c + a.a_n + a.a_t - a.qOverP) > 0.5 * std::abs(a.a_cf));
}

TEST_CASE("fabric: isotropic contacts have no anisotropy, branches off the normal give a_s", "[micro]")
{
    const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero();
    ContactSnapshot s = syntheticFabric(Z, Z, Z, 1.0, 0.01, 100000);
    Anisotropy a = anisotropy(s);
    CHECK(a.Ac.cwiseAbs().maxCoeff() < 0.03);  // sampling, as above
    CHECK(a.sum() == Approx(a.qOverP).margin(0.02));
    // Tilt every branch by 0.5 rad towards the z axis (towards +z for upper normals, -z for
    // lower ones, so the tilts do not cancel): f (x) (l - ell n) then has a deviator of its own.
    for (auto& c : s.contacts) {
        const Eigen::Vector3d t = (c.normal.z() < 0 ? -1.0 : 1.0) * (Eigen::Vector3d::UnitZ() - c.normal.z() * c.normal);
        if (t.norm() < 1e-9) continue;
        const Eigen::Vector3d l = 0.01 * (std::cos(0.5) * c.normal + std::sin(0.5) * t.normalized());
        c.branch = -l, c.ra = -0.5 * l, c.rb = 0.5 * l;
    }
    a = anisotropy(s);
    const Eigen::Matrix3d sigma = directStress(s), sym = 0.5 * (sigma + sigma.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
    // Independent: the shape term as the deviator of (1/V) sum f (x) l_perp along e1, e3.
    Eigen::Matrix3d perp = Eigen::Matrix3d::Zero();
    for (const auto& c : s.contacts) {
        const Eigen::Vector3d l = -c.branch;
        perp += (c.fn + c.ft) * (l - l.dot(c.normal) * c.normal).transpose() / s.volume();
    }
    perp = 0.5 * (perp + perp.transpose());
    const Eigen::Vector3d e1 = es.eigenvectors().col(2), e3 = es.eigenvectors().col(0);
    // 1e-4: sigma's two lateral eigenvalues are nearly equal here, so e3 within that plane
    // rests on rounding-level differences between the two sums.
    CHECK(a.a_s == Approx((e1.dot(perp * e1) - e3.dot(perp * e3)) / (sym.trace() / 3)).epsilon(1e-4));
    CHECK(std::abs(a.a_s) > 0.05);
    CHECK(a.sum() == Approx(a.qOverP).margin(0.03));
}

TEST_CASE("subnetworks: the partition by contact deviation angle sums to the total (Eq. 8, 10)", "[micro]")
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    ContactSnapshot s;
    s.box = {0.3, 0.3, 0.4}, s.bodies = 50;
    std::vector<int> expected(9, 0);
    for (int k = 0; k < 2000; ++k) {
        ContactSample c;
        c.a = k % 50, c.b = (k * 7 + 1) % 50;
        c.normal = randomUnit(rng);
        const double fn = 1 + 3 * u(rng) * (1 + std::abs(c.normal.z()));
        c.fn = fn * c.normal, c.ft = 0.3 * fn * c.normal.unitOrthogonal();
        c.point = Eigen::Vector3d(u(rng), u(rng), u(rng));
        // Branches at prescribed angles to each body's outward normal (a: -n, b: +n).
        const double alphaA = 85 * u(rng), alphaB = 85 * u(rng);
        const Eigen::Vector3d axis = c.normal.unitOrthogonal();
        c.ra = 0.01 * (Eigen::AngleAxisd(alphaA * M_PI / 180, axis) * -c.normal), c.rb = 0.012 * (Eigen::AngleAxisd(alphaB * M_PI / 180, axis) * c.normal);
        c.branch = (c.point - c.rb) - (c.point - c.ra);
        ++expected[std::size_t(std::min(int(alphaA / 10), 8))], ++expected[std::size_t(std::min(int(alphaB / 10), 8))];
        CHECK(contactDeviationAngle(c.ra, -c.normal) == Approx(alphaA).margin(1e-9));
        s.contacts.push_back(c);
    }
    ContactSample wall;  // wall contacts are not part of Eq. 7's body network
    wall.a = 3, wall.b = -2, wall.normal = Eigen::Vector3d::UnitZ(), wall.fn = Eigen::Vector3d(0, 0, 50), wall.ra = Eigen::Vector3d(0, 0, -0.01);
    s.contacts.push_back(wall);
    const Subnetworks sn = contactSubnetworks(s);
    REQUIRE(sn.groups.size() == 9);
    for (int j = 0; j < 9; ++j) CHECK(sn.groups[std::size_t(j)].branches == expected[std::size_t(j)]);
    const Eigen::Matrix3d direct = directStress(s);
    const double scale = direct.cwiseAbs().maxCoeff();
    CHECK((sn.sigma - direct).cwiseAbs().maxCoeff() < 1e-12 * scale);  // Eq. 8a: rounding only
    double w = 0, qSum = 0;
    for (const auto& g : sn.groups) w += g.weight, qSum += g.q;
    CHECK(w == Approx(1).epsilon(1e-12));
    CHECK(qSum == Approx(sn.q).epsilon(1e-12));
    CHECK(sn.eq10() == Approx(sn.q / sn.p).epsilon(1e-12));  // Eq. 10
    // Spheres: every branch along the normal, all in the first group with weight 1.
    for (auto& c : s.contacts) c.ra = -0.01 * c.normal, c.rb = 0.01 * c.normal;
    const Subnetworks sp = contactSubnetworks(s);
    CHECK(sp.groups[0].branches == 4000);
    CHECK(sp.groups[0].weight == Approx(1).epsilon(1e-12));
    CHECK_THROWS_AS(contactSubnetworks(s, 0), Error);
    CHECK_THROWS_AS(contactSubnetworks(s, 10, 20), Error);
}

TEST_CASE("friction mobilization: ratio of means and mean of ratios", "[micro]")
{
    ContactSnapshot s;
    s.box = {1, 1, 1}, s.bodies = 4;
    auto add = [&](int b, double fn, double ft, bool sliding) {
        ContactSample c;
        c.a = 0, c.b = b, c.normal = Eigen::Vector3d::UnitX(), c.fn = Eigen::Vector3d(fn, 0, 0), c.ft = Eigen::Vector3d(0, ft, 0), c.sliding = sliding;
        s.contacts.push_back(c);
    };
    add(1, 1, 0.5, true), add(2, 3, 0.3, false), add(-1, 10, 5, true) /* wall: left out */, add(3, 0, 0, false) /* no force: left out */;
    const FrictionMobilization m = frictionMobilization(s);
    CHECK(m.contacts == 2);
    CHECK(m.ratioOfMeans == Approx(0.8 / 4));
    CHECK(m.meanOfRatios == Approx((0.5 + 0.1) / 2));
    CHECK(m.slidingFraction == Approx(0.5));
    CHECK(m.meanNormalForce == Approx(2));
}

TEST_CASE("contact snapshots: exact round trip, another version, truncation and garbage are errors", "[micro]")
{
    const fs::path dir = fs::temp_directory_path() / "lsgrain-test-micro";
    fs::remove_all(dir);
    fs::create_directories(dir / "run" / "contacts");
    const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero();
    ContactSnapshot s = syntheticFabric(axisymmetric(0.3, Eigen::Matrix3d::Identity()), Z, Z, 1.0, 0.01, 500);
    s.time = 1.25, s.step = 4200, s.contacts[3].sliding = true, s.contacts[4].b = -3;
    const std::string path = (dir / "run" / "contacts" / "contacts_0000004200.bin").string();
    writeContactSnapshot(s, path);
    writeContactSnapshotCsv(s, (dir / "run" / "contacts" / "contacts_0000004200.csv").string());
    const ContactSnapshot r = readContactSnapshot(path);
    CHECK(r.time == s.time);
    CHECK(r.step == s.step);
    CHECK(r.box == s.box);
    REQUIRE(r.contacts.size() == s.contacts.size());
    bool same = true;
    for (std::size_t k = 0; k < s.contacts.size(); ++k) {
        const auto &x = s.contacts[k], &y = r.contacts[k];
        same = same && x.a == y.a && x.b == y.b && x.sliding == y.sliding && x.normal == y.normal && x.fn == y.fn && x.ft == y.ft &&
               x.ra == y.ra && x.rb == y.rb && x.branch == y.branch && x.point == y.point;
    }
    CHECK(same);
    std::ifstream csv(dir / "run" / "contacts" / "contacts_0000004200.csv");
    std::string line;
    int lines = 0;
    while (std::getline(csv, line)) ++lines;
    CHECK(lines == 502);  // comment, header, one row per contact

    const AnalyzeResult a = analyzeRun((dir / "run").string());
    CHECK(a.snapshots == 1);
    CHECK(a.critical == 1);
    CHECK(fs::exists(dir / "run" / "analysis" / "micro_snapshots.csv"));
    CHECK(fs::exists(dir / "run" / "analysis" / "force_chains_0000004200.vtp"));

    // Another version: patch the version field right after the 8-byte magic.
    std::string bytes;
    {
        std::ifstream f(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(f), {});
    }
    std::string other = bytes;
    other[8] = 2;
    const std::string otherPath = (dir / "other.bin").string(), shortPath = (dir / "short.bin").string(), junkPath = (dir / "junk.bin").string();
    std::ofstream(otherPath, std::ios::binary) << other;
    std::ofstream(shortPath, std::ios::binary) << bytes.substr(0, bytes.size() - 10);
    std::ofstream(junkPath, std::ios::binary) << "not a snapshot at all";
    CHECK_THROWS_WITH(readContactSnapshot(otherPath), Catch::Contains("other.bin: contact snapshot format version 2"));
    CHECK_THROWS_WITH(readContactSnapshot(shortPath), Catch::Contains("short.bin: truncated"));
    CHECK_THROWS_WITH(readContactSnapshot(junkPath), Catch::Contains("junk.bin: not an lsgrain contact snapshot"));
    // analyze on a run with a truncated snapshot: an error naming it, and the old analysis kept.
    fs::copy_file(shortPath, dir / "run" / "contacts" / "contacts_0000009000.bin");
    CHECK_THROWS_WITH(analyzeRun((dir / "run").string()), Catch::Contains("contacts_0000009000.bin: truncated"));
    CHECK(fs::exists(dir / "run" / "analysis" / "micro_snapshots.csv"));
    int staging = 0;
    for (const auto& e : fs::directory_iterator(dir / "run")) staging += e.path().filename().string().find("staging") != std::string::npos;
    CHECK(staging == 0);
    for (const auto& e : fs::directory_iterator(dir / "run" / "analysis")) staging += e.path().filename().string().find("staging") != std::string::npos;
    CHECK(staging == 0);
    // A new analysis replaces the old one as a whole: a file only the old one had is gone.
    fs::remove(dir / "run" / "contacts" / "contacts_0000009000.bin");
    std::ofstream(dir / "run" / "analysis" / "force_chains_0000000001.vtp") << "stale";
    CHECK(analyzeRun((dir / "run").string()).snapshots == 1);
    CHECK(fs::exists(dir / "run" / "analysis" / "force_chains_0000004200.vtp"));
    CHECK(!fs::exists(dir / "run" / "analysis" / "force_chains_0000000001.vtp"));
    CHECK_THROWS_WITH(analyzeRun((dir / "nowhere").string()), Catch::Contains("no contacts/ folder"));
    fs::remove_all(dir);
}
