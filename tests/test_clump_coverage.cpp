// ClumpCoverage::gain against a brute-force sum written here: the union's phi kept in a plain array
// (min over the added spheres of |x - c| - r, stored as float), the gain summed over every voxel of
// the box in (k, j, i) order. The skips inside gain() (covered bricks, bricks the union already
// beats, the box of the last evaluation) may leave out only zero terms, so the two agree to the bit,
// with and without the narrowing box, as spheres are added.
#include "lsgrain/clumps/clump_coverage.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

using namespace lsgrain;

namespace {

struct BruteForce {
    int n;
    std::vector<float> phi;
    MassWeightTable w;
    explicit BruteForce(int n_, double eps) : n(n_), phi(std::size_t(n_) * n_ * n_, std::numeric_limits<float>::max()), w(eps, true) {}
    double d(const SphereCandidate& s, int i, int j, int k) const
    {
        const double d2 = double(j - s.j) * (j - s.j) + double(k - s.k) * (k - s.k) + double(i - s.i) * (i - s.i);
        return std::sqrt(d2) - s.r;
    }
    bool inReach(const SphereCandidate& s, int i, int j, int k) const
    {
        const double R = s.r + w.reach();
        const double dyz = double(j - s.j) * (j - s.j) + double(k - s.k) * (k - s.k);
        return dyz < R * R && dyz + double(i - s.i) * (i - s.i) < R * R;
    }
    double gain(const SphereCandidate& s) const
    {
        double g = 0;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    if (!inReach(s, i, j, k)) continue;
                    const double cur = phi[(std::size_t(k) * n + j) * n + i], dd = d(s, i, j, k);
                    if (cur <= -w.reach() || dd >= cur) continue;
                    g += w(dd) - w(std::min(cur, w.reach()));
                }
        return g;
    }
    void add(const SphereCandidate& s)
    {
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    if (!inReach(s, i, j, k)) continue;
                    float& cur = phi[(std::size_t(k) * n + j) * n + i];
                    const double dd = d(s, i, j, k);
                    if (dd < cur) cur = float(dd);
                }
    }
};

}  // namespace

TEST_CASE("ClumpCoverage::gain equals a brute-force sum to the bit, with and without its box", "[clumps]")
{
    const int n = 36;
    const double eps = 1.5;
    ClumpCoverage cover(openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(n - 1)), 1e-3, eps);
    BruteForce ref(n, eps);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> at(4, n - 5);
    std::uniform_real_distribution<float> radius(1.0f, 9.0f);
    std::vector<SphereCandidate> cand(60);
    for (auto& c : cand) c = {at(rng), at(rng), at(rng), radius(rng)};
    std::vector<GainBox> boxes(cand.size());
    int checked = 0, positive = 0, narrowed = 0;
    for (int step = 0; step < 25; ++step) {
        std::size_t best = 0;
        double bestGain = -1;
        for (std::size_t c = 0; c < cand.size(); ++c) {
            const double g = ref.gain(cand[c]);
            REQUIRE(cover.gain(cand[c]) == g);              // exact: only zero terms skipped
            REQUIRE(cover.gain(cand[c], &boxes[c]) == g);  // the box of the last evaluation bounds the next
            ++checked;
            positive += g > 0;
            const GainBox& b = boxes[c];
            narrowed += b.hi[0] - b.lo[0] < int(2 * (cand[c].r + 2.5));
            if (g > bestGain) bestGain = g, best = c;
        }
        if (bestGain <= 0) break;
        cover.add(cand[best]);
        ref.add(cand[best]);
    }
    // the test exercised what it claims: many gains, most of them positive, boxes narrower than the balls
    CHECK(checked >= 600);
    CHECK(positive >= 200);
    CHECK(narrowed >= 200);
}
