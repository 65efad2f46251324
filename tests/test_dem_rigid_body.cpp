// Rigid-body integration (dem/rigid_body.h) against analytic motion and conservation laws.
#include "lsgrain/dem/rigid_body.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

TEST_CASE("velocity Verlet is exact for a constant force", "[dem]")
{
    lsgrain::Body b;
    b.v = Eigen::Vector3d(0.3, -0.1, 2.0);
    const double m = 0.7, dt = 1e-3;
    const Eigen::Vector3d F(0, 0, -9.81 * m), I(1, 1, 1);
    for (int k = 0; k < 1000; ++k) {
        lsgrain::kick(b, m, I, F, Eigen::Vector3d::Zero(), dt / 2);
        lsgrain::drift(b, I, dt);
        lsgrain::kick(b, m, I, F, Eigen::Vector3d::Zero(), dt / 2);
    }
    const double t = 1.0;
    const Eigen::Vector3d x = Eigen::Vector3d(0.3, -0.1, 2.0) * t + F / m * (t * t / 2);
    CHECK((b.x - x).norm() < 1e-12);  // exact for a quadratic trajectory (rounding only)
}

TEST_CASE("free asymmetric body: |L| exact, energy bounded", "[dem]")
{
    lsgrain::Body b;
    const Eigen::Vector3d I(1.0, 2.0, 3.0);
    b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    b.w = b.q * Eigen::Vector3d(0.2, 3.0, 0.4);  // near the unstable middle axis: it tumbles
    const Eigen::Vector3d L0 = lsgrain::angularMomentum(b, I);
    const double E0 = lsgrain::kineticEnergy(b, 1.0, I), dt = 1e-3;
    double worstE = 0;
    for (int k = 0; k < 20000; ++k) {
        lsgrain::drift(b, I, dt);
        worstE = std::max(worstE, std::abs(lsgrain::kineticEnergy(b, 1.0, I) / E0 - 1));
    }
    const Eigen::Vector3d L = lsgrain::angularMomentum(b, I);
    std::printf("free body, 20000 steps: |L - L0|/|L0| %.2e, max |E/E0 - 1| %.2e, |q| - 1 %.1e\n", (L - L0).norm() / L0.norm(),
                worstE, b.q.norm() - 1);
    CHECK((L - L0).norm() < 1e-10 * L0.norm());  // each sub-step is an exact rotation: rounding only
    CHECK(worstE < 1e-4);                        // second-order symplectic: bounded O(dt^2) energy error
    CHECK(std::abs(b.q.norm() - 1) < 1e-12);
}

TEST_CASE("symmetric top: body-frame precession at (I3 - I1)/I1 w3, second order", "[dem]")
{
    const Eigen::Vector3d I(1.0, 1.0, 2.5);
    const double a = 0.8, c = 2.0, T = 3.0, Omega = (I[2] - I[0]) / I[0] * c;
    auto errorAt = [&](double dt) {
        lsgrain::Body b;
        b.w = Eigen::Vector3d(a, 0, c);  // body = world at t = 0
        const int n = int(std::lround(T / dt));
        for (int k = 0; k < n; ++k) lsgrain::drift(b, I, dt);
        const Eigen::Vector3d wb = b.q.conjugate() * b.w;
        // Euler: I1 w1' = (I2 - I3) w2 w3, I1 w2' = (I3 - I1) w3 w1: w3 constant, (w1, w2) turns at +Omega.
        const Eigen::Vector3d exact(a * std::cos(Omega * T), a * std::sin(Omega * T), c);
        return (wb - exact).norm();
    };
    const double e1 = errorAt(1e-3), e2 = errorAt(5e-4);
    std::printf("symmetric top at t = 3 s: |w_body - exact| %.2e (dt 1e-3), %.2e (dt 5e-4), ratio %.2f\n", e1, e2, e1 / e2);
    CHECK(e1 < 1e-4);
    CHECK(e1 / e2 == Approx(4.0).epsilon(0.15));  // second order
}

TEST_CASE("dampedKick: global damping, then Cundall's local damping per component, then the kick", "[dem]")
{
    // A spherical body (I = 1), so the angular velocity is L / I in any orientation.
    lsgrain::Body b;
    b.v = Eigen::Vector3d(1, -2, 0);
    b.w = Eigen::Vector3d(0, 3, -1);
    const double m = 2, h = 0.5;
    const Eigen::Vector3d I(1, 1, 1), F(4, 4, 4), T(-2, 2, 6);
    lsgrain::Body g = b, l = b, none = b;
    lsgrain::dampedKick(g, m, I, F, T, {0, 0.5}, h);
    // F - c m v = (4, 4, 4) - 0.5 * 2 * (1, -2, 0) = (3, 6, 4); T - c I w = (-2, 2, 6) - 0.5 (0, 3, -1) = (-2, 0.5, 6.5)
    CHECK((g.v - (b.v + Eigen::Vector3d(3, 6, 4) / m * h)).norm() < 1e-15);  // exact in binary: rounding only
    CHECK((g.w - (b.w + Eigen::Vector3d(-2, 0.5, 6.5) * h)).norm() < 1e-14);  // through the rotation: rounding only
    lsgrain::dampedKick(l, m, I, F, T, {0.25, 0}, h);
    // F_k - 0.25 |F_k| sign(v_k) = (3, 5, 4); T_k - 0.25 |T_k| sign(w_k) = (-2, 1.5, 7.5)
    CHECK((l.v - (b.v + Eigen::Vector3d(3, 5, 4) / m * h)).norm() < 1e-15);
    CHECK((l.w - (b.w + Eigen::Vector3d(-2, 1.5, 7.5) * h)).norm() < 1e-14);
    lsgrain::dampedKick(none, m, I, F, T, {}, h);
    lsgrain::Body plain = b;
    lsgrain::kick(plain, m, I, F, T, h);
    CHECK(none.v == plain.v);  // no damping: kick() itself, bit for bit
    CHECK(none.w == plain.w);
}
