// BroadPhase (dem/broad_phase.h) against a brute-force all-pairs search while bodies move.
#include "lsgrain/dem/broad_phase.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <set>

TEST_CASE("broad phase: every touching pair is listed, rebuilds only when bodies moved half the skin", "[dem]")
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const int n = 400;
    std::vector<Eigen::Vector3d> x(n), v(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
        x[i] = Eigen::Vector3d(U(rng), U(rng), U(rng)) * 0.5;
        v[i] = Eigen::Vector3d(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5) * 0.02;
        r[i] = 0.01 + 0.02 * U(rng);  // polydisperse bounding radii
    }
    const double skin = 0.004, dt = 0.01;
    lsgrain::BroadPhase bp(skin);
    long missed = 0, listedTouching = 0;
    const int steps = 300;
    for (int s = 0; s < steps; ++s) {
        bp.update(x, r);
        const std::set<std::pair<int, int>> listed(bp.pairs().begin(), bp.pairs().end());
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                if ((x[i] - x[j]).norm() < r[i] + r[j]) {  // bounding spheres overlap now
                    ++listedTouching;
                    missed += !listed.count({i, j});
                }
        for (int i = 0; i < n; ++i) x[i] += v[i] * dt;
    }
    std::printf("broad phase: %ld touching pairs over %d steps, %ld missed, %ld rebuilds\n", listedTouching, steps, missed,
                bp.rebuilds());
    CHECK(listedTouching > 1000);       // the test does exercise contacts
    CHECK(missed == 0);                 // the skin rule loses nothing
    CHECK(bp.rebuilds() < steps / 5);   // fastest body 0.017 m/s: half the skin takes >= 11 steps (~26 rebuilds)
    CHECK(bp.rebuilds() > 1);
}
