#include "lsgrain/clumps/clump_coverage.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace lsgrain {

ClumpCoverage::ClumpCoverage(const openvdb::CoordBBox& box, double voxel, double epsilonVoxels)
    : phi_(box, std::numeric_limits<float>::max()), voxel_(voxel), weight_(epsilonVoxels, true),
      reach_(weight_.reach()), bricksPerRow_((phi_.nx + 7) / 8),
      brickMax_(std::size_t(bricksPerRow_) * phi_.ny * phi_.nz, std::numeric_limits<float>::max())
{
}

/// f(index, i, j, k, cur, d): every voxel of the box within r + reach of the centre, cur its phi,
/// d = |x - c| - r (voxels), in (k, j, i) order.
template <class F>
void ClumpCoverage::forEachVoxel(const SphereCandidate& s, F&& f) const
{
    const double R = s.r + reach_;
    const int e = int(std::ceil(R));
    const int k0 = std::max(0, s.k - e), k1 = std::min(phi_.nz - 1, s.k + e);
    const int j0 = std::max(0, s.j - e), j1 = std::min(phi_.ny - 1, s.j + e);
    const int i0 = std::max(0, s.i - e), i1 = std::min(phi_.nx - 1, s.i + e);
    const double R2 = R * R;
    for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j) {
            const double dyz = double(j - s.j) * (j - s.j) + double(k - s.k) * (k - s.k);
            if (dyz >= R2) continue;
            for (int i = i0; i <= i1; ++i) {
                const double d2 = dyz + double(i - s.i) * (i - s.i);
                if (d2 >= R2) continue;
                const std::size_t n = phi_.index(i, j, k);
                f(n, i, j, k, double(phi_.values[n]), std::sqrt(d2) - s.r);
            }
        }
}

// The sum over forEachVoxel's voxels and order of w(d) - w(min(cur, reach)) where d < cur and
// cur > -reach. The voxels that cannot add are left out before the square root: a brick whose
// largest phi is <= -reach (covered) or <= the least d over the brick, then single voxels with
// cur <= -reach, cur + r <= 0 or d2 clearly >= (cur + r)^2 (cur and r are floats: cur + r is exact
// in double; the 1e-9 margins keep the tests exact). Only zero terms are left out: the same sum.
// A voxel adds (d < cur, cur > -reach) only while it did at the last evaluation (phi only falls):
// `box`, where given, holds the box of the adding voxels of the last evaluation, and the next one
// visits only that box.
double ClumpCoverage::gain(const SphereCandidate& s, GainBox* box) const
{
    const double R = s.r + reach_;
    const int e = int(std::ceil(R));
    int k0 = std::max(0, s.k - e), k1 = std::min(phi_.nz - 1, s.k + e);
    int j0 = std::max(0, s.j - e), j1 = std::min(phi_.ny - 1, s.j + e);
    int ilo = 0, ihi = phi_.nx - 1;
    if (box && box->seen) {
        k0 = std::max(k0, box->lo[2]), k1 = std::min(k1, box->hi[2]);
        j0 = std::max(j0, box->lo[1]), j1 = std::min(j1, box->hi[1]);
        ilo = box->lo[0], ihi = box->hi[0];
    }
    GainBox next;
    next.seen = true;
    const double R2 = R * R, r = s.r;
    const float covered = float(-reach_);
    double g = 0;
    for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j) {
            const double dyz = double(j - s.j) * (j - s.j) + double(k - s.k) * (k - s.k);
            if (dyz >= R2) continue;
            const int w = int(std::sqrt(R2 - dyz)) + 1;  // |i - s.i| > w has d2 > R2
            const int i0 = std::max(ilo, s.i - w), i1 = std::min(ihi, s.i + w);
            const float* row = phi_.values.data() + phi_.index(0, j, k);
            const float* bmax = brickMax_.data() + brick(j, k);
            for (int i = i0; i <= i1; ++i) {
                if ((i & 7) == 0 || i == i0) {
                    const float m = bmax[i >> 3];
                    const int near = std::min(std::max(s.i, i), std::min(i | 7, i1)) - s.i;  // nearest voxel of the brick's part
                    if (m <= covered || double(m) + r <= 0.0 || (dyz + double(near) * near) * (1.0 - 1e-9) >= (double(m) + r) * (double(m) + r)) {
                        i |= 7;  // the rest of the brick
                        continue;
                    }
                }
                const float cur = row[i];
                const double t = double(cur) + r;
                const double d2 = dyz + double(i - s.i) * (i - s.i);
                if (cur <= covered || t <= 0.0 || d2 >= R2 || d2 > t * t * (1.0 + 1e-9)) continue;
                const double d = std::sqrt(d2) - r;
                if (d >= cur) continue;
                g += weight_(d) - weight_(std::min(double(cur), reach_));
                next.include(i, j, k);
            }
        }
    if (box) *box = next;
    return g;
}

void ClumpCoverage::add(const SphereCandidate& s)
{
    const double ci = 0.5 * (phi_.nx - 1), cj = 0.5 * (phi_.ny - 1), ck = 0.5 * (phi_.nz - 1);
    DenseField& phi = phi_;
    forEachVoxel(s, [&](std::size_t n, int i, int j, int k, double cur, double d) {
        if (d >= cur) return;
        phi.values[n] = float(d);
        const double dw = weight_(d) - weight_(std::min(cur, reach_));
        if (dw == 0.0) return;
        const double x[3] = {i - ci, j - cj, k - ck};
        s0_ += dw;
        for (int a = 0; a < 3; ++a) {
            s1_[a] += dw * x[a];
            for (int b = 0; b < 3; ++b) s2_[a][b] += dw * x[a] * x[b];
        }
    });
    // phi only falls: the bricks the ball touched get their new maxima
    const int e = int(std::ceil(s.r + reach_));
    const int i0 = std::max(0, s.i - e) >> 3, i1 = std::min(phi_.nx - 1, s.i + e) >> 3;
    for (int k = std::max(0, s.k - e); k <= std::min(phi_.nz - 1, s.k + e); ++k)
        for (int j = std::max(0, s.j - e); j <= std::min(phi_.ny - 1, s.j + e); ++j) {
            const float* row = phi_.values.data() + phi_.index(0, j, k);
            float* bmax = brickMax_.data() + brick(j, k);
            for (int b = i0; b <= i1; ++b) {
                float m = row[8 * b];
                for (int i = 8 * b + 1; i < std::min(8 * b + 8, phi_.nx); ++i) m = std::max(m, row[i]);
                bmax[b] = m;
            }
        }
}

double ClumpCoverage::volume() const { return s0_ * voxel_ * voxel_ * voxel_; }

Eigen::Vector3d ClumpCoverage::principalMoments(double density) const
{
    if (!(s0_ > 0)) return Eigen::Vector3d::Zero();
    Eigen::Matrix3d S;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) S(a, b) = s2_[a][b] - s1_[a] * s1_[b] / s0_ + (a == b ? s0_ / 12.0 : 0.0);
    const double h5 = std::pow(voxel_, 5);
    const Eigen::Matrix3d J = (S.trace() * Eigen::Matrix3d::Identity() - S) * (density * h5);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J, Eigen::EigenvaluesOnly);
    return es.eigenvalues();
}

}  // namespace lsgrain
