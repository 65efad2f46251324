// Node lists of a pair (dem/pair_contact.h): the relative-motion bound and the contract that a kept
// list gives the same penetrating nodes, bit for bit, as a list built afresh at every step.
#include "dem_support.h"
#include "lsgrain/dem/pair_contact.h"

#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

namespace {

lsgrain::Pose poseOf(const lsgrain::Body& b) { return {b.q.toRotationMatrix(), b.x}; }

Eigen::Quaterniond randomRotation(std::mt19937& rng, double maxAngle)
{
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const Eigen::Vector3d axis = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized();
    return Eigen::Quaterniond(Eigen::AngleAxisd(maxAngle * 0.5 * (U(rng) + 1), axis));
}

}  // namespace

TEST_CASE("relativeMotion bounds how far a's points moved in b's frame, and is 0 for a shared rigid motion", "[dem]")
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const double ra = 0.01;
    double worstRatio = 0, shared = 0;
    for (int k = 0; k < 2000; ++k) {
        lsgrain::Body a0, b0;
        a0.x = 0.02 * Eigen::Vector3d(U(rng), U(rng), U(rng)), b0.x = 0.02 * Eigen::Vector3d(U(rng), U(rng), U(rng));
        a0.q = randomRotation(rng, M_PI), b0.q = randomRotation(rng, M_PI);
        lsgrain::Body a = a0, b = b0;
        a.x += 1e-3 * Eigen::Vector3d(U(rng), U(rng), U(rng)), b.x += 1e-3 * Eigen::Vector3d(U(rng), U(rng), U(rng));
        a.q = randomRotation(rng, 0.2) * a.q, b.q = randomRotation(rng, 0.2) * b.q;
        const double bound = lsgrain::relativeMotion(a, ra, a0.x, a0.q, b, b0.x, b0.q);
        for (int p = 0; p < 20; ++p) {  // points of a within ra of its centroid, in b's body frame then and now
            const Eigen::Vector3d y = ra * Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized() * std::abs(U(rng));
            const Eigen::Vector3d then = b0.q.conjugate() * (a0.x + a0.q * y - b0.x), now = b.q.conjugate() * (a.x + a.q * y - b.x);
            worstRatio = std::max(worstRatio, (now - then).norm() / bound);
        }
        // The same rigid motion of both (a packing translating and turning as one): no relative motion.
        const Eigen::Quaterniond Q = randomRotation(rng, 1.0);
        const Eigen::Vector3d u = 0.05 * Eigen::Vector3d(U(rng), U(rng), U(rng));
        lsgrain::Body a2 = a0, b2 = b0;
        a2.x = Q * a0.x + u, a2.q = Q * a0.q, b2.x = Q * b0.x + u, b2.q = Q * b0.q;
        shared = std::max(shared, lsgrain::relativeMotion(a2, ra, a0.x, a0.q, b2, b0.x, b0.q));
    }
    std::printf("relativeMotion: largest point displacement / bound %.4f, shared rigid motion gives %.2e m\n", worstRatio, shared);
    CHECK(worstRatio <= 1.0);
    CHECK(worstRatio > 0.5);    // not a loose bound: some point moves at least half of it
    CHECK(shared < 1e-15);      // rounding of O(0.05 m) coordinates
}

TEST_CASE("a kept node list gives the same contact bits as one built afresh at every step", "[dem]")
{
    const auto sa = test::shapeOf(*test::ellipsoidGrid({0.012, 0.009, 0.007}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0004), 1500);
    const auto sb = test::shapeOf(*test::ellipsoidGrid({0.010, 0.010, 0.008}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0004), 1500);
    lsgrain::LinearLawParams p;
    p.mode = lsgrain::LinearLawParams::Mode::node;
    const lsgrain::LinearContactLaw law(p);
    const double margin = 0.0004;
    for (const bool both : {true, false}) {
        lsgrain::Body A, B;
        A.x = Eigen::Vector3d(0, 0, 0), B.x = Eigen::Vector3d(0.0205, 0.001, 0.0);
        lsgrain::NodeCache kept;
        lsgrain::ContactHistory hk, hf;
        long keptSamples = 0, freshSamples = 0;
        int rebuilds = 0, touching = 0, differ = 0;
        for (int s = 0; s < 400; ++s) {
            // Both bodies carried by one large rigid motion (shear-like drift and a turn), with a slow
            // relative rocking that makes the overlap come and go.
            const double t = s * 1e-3;
            const Eigen::Quaterniond Q(Eigen::AngleAxisd(3.0 * t, Eigen::Vector3d(0.2, 1, 0.4).normalized()));
            const Eigen::Vector3d drift(0.3 * t, -0.1 * t, 0.05 * t);
            A.x = drift, A.q = Q;
            B.x = drift + Q * Eigen::Vector3d(0.0222 - 0.0012 * std::sin(20 * t), 0.001, 0.0005 * std::cos(13 * t));
            B.q = Q * Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * std::sin(7 * t), Eigen::Vector3d::UnitZ()));
            const lsgrain::PairContactOptions o{margin, both, 0.0};
            lsgrain::NodeCache fresh;
            const auto ek = lsgrain::evaluateBodyPair(*sa, A, poseOf(A), *sb, B, poseOf(B), law, o, 1e-6, kept, hk);
            const auto ef = lsgrain::evaluateBodyPair(*sa, A, poseOf(A), *sb, B, poseOf(B), law, o, 1e-6, fresh, hf);
            keptSamples += ek.samples, freshSamples += ef.samples, rebuilds += ek.rebuilds;
            touching += ek.geometry.touching();
            const auto& g = ek.geometry;
            const auto& h = ef.geometry;
            if (g.count != h.count || std::memcmp(g.S.data(), h.S.data(), sizeof(double) * 3) != 0 ||
                std::memcmp(g.M.data(), h.M.data(), sizeof(double) * 3) != 0 || g.W != h.W || g.depth != h.depth ||
                std::memcmp(ek.force.normal.data(), ef.force.normal.data(), sizeof(double) * 3) != 0)
                ++differ;
        }
        std::printf("kept node lists (%s): %d of 400 steps touching, %d rebuilds, %.1f samples/step kept against %.1f fresh, %d differ\n",
                    both ? "both directions" : "one direction", touching, rebuilds, keptSamples / 400.0, freshSamples / 400.0, differ);
        CHECK(differ == 0);
        CHECK(touching > 100);                     // the overlap came and went
        CHECK(touching < 400);
        CHECK(rebuilds < 200);                     // the shared motion alone (0.32 mm and 3 mrad a step) moves
                                                   // each body more than the margin: absolute motion rebuilds every step
        CHECK(keptSamples < freshSamples / 2);     // and the kept list samples far fewer nodes
    }
}
