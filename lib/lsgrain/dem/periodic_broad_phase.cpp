#include "lsgrain/dem/periodic_broad_phase.h"

#include "lsgrain/error.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace lsgrain {

bool PeriodicPair::operator<(const PeriodicPair& o) const
{
    return std::make_tuple(i, j, n.x(), n.y(), n.z()) < std::make_tuple(o.i, o.j, o.n.x(), o.n.y(), o.n.z());
}

PeriodicBroadPhase::PeriodicBroadPhase(double skin) : skin_(skin)
{
    if (!(skin > 0 && std::isfinite(skin))) throw Error("broad-phase skin must be positive (m)");
}

void checkMinimumImage(const PeriodicCell& cell, double rMax, double skin)
{
    // No body may reach its own image; a body may meet more than one image of a partner (each is
    // a contact of its own), so this is all the cell needs.
    const double need = 2 * rMax + skin, w = cell.widths().minCoeff();
    if (!(w >= need))
        throw Error("periodic cell: its narrowest width " + num(w) + " m is below the minimum-image width " + num(need) +
                    " m, D + skin for the largest body's bounding diameter D = " + num(2 * rMax) + " m (it would reach its own image)");
}

void PeriodicBroadPhase::restore(std::vector<Eigen::Vector3d> s0, const Eigen::Matrix3d& H0, std::vector<PeriodicPair> pairs, long rebuilds)
{
    s0_ = std::move(s0), H0_ = H0, pairs_ = std::move(pairs), rebuilds_ = rebuilds;
}

bool PeriodicBroadPhase::update(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3i>& k, const std::vector<double>& r,
                                const PeriodicCell& cell, bool force)
{
    if (x.size() != r.size() || x.size() != k.size()) throw Error("broad phase: positions, images and radii differ in count");
    if (x.empty()) return false;
    const double rMax = *std::max_element(r.begin(), r.end());
    checkMinimumImage(cell, rMax, skin_);
    bool stale = force || s0_.size() != x.size();
    if (!stale) {
        // A pair's gap shrinks by at most the two bodies' strays from the mean flow plus the
        // cell's strain since the build times their distance (< 2 rMax + skin).
        const double strain = (cell.H * H0_.inverse() - Eigen::Matrix3d::Identity()).norm();
        double stray = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const Eigen::Vector3d X = x[i] + cell.H * k[i].cast<double>();
            stray = std::max(stray, (X - (cell.origin + cell.H * s0_[i])).norm());
        }
        stale = 2 * stray + strain * (2 * rMax + skin_) > skin_;
    }
    if (!stale) return false;
    rebuild(x, k, r, cell);
    return true;
}

void PeriodicBroadPhase::rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3i>& k, const std::vector<double>& r,
                                 const PeriodicCell& cell)
{
    ++rebuilds_;
    const std::size_t n = x.size();
    const Eigen::Matrix3d Hinv = cell.H.inverse();
    H0_ = cell.H;
    s0_.resize(n);
    const double rMax = *std::max_element(r.begin(), r.end()), range = 2 * rMax + skin_;
    // Bins per axis: a bin's width across the faces at least the range, so partners lie in the
    // 27 bins around a body (cell coordinates differ by at most range / width <= 1 per axis); with
    // fewer than 3 bins on an axis a bin is met at several wraps: each is another image.
    const Eigen::Vector3d w = cell.widths();
    Eigen::Vector3i m;
    for (int a = 0; a < 3; ++a) m[a] = std::max(1, int(std::floor(w[a] / range)));
    std::vector<Eigen::Vector3d> s(n);
    std::vector<Eigen::Vector3i> bin(n);
    std::vector<std::vector<int>> bins(std::size_t(m.prod()));
    auto binIndex = [&](const Eigen::Vector3i& b) { return std::size_t((b.z() * m.y() + b.y()) * m.x() + b.x()); };
    for (std::size_t i = 0; i < n; ++i) {
        s0_[i] = Hinv * (x[i] + cell.H * k[i].cast<double>() - cell.origin);
        s[i] = Hinv * (x[i] - cell.origin);
        for (int a = 0; a < 3; ++a) bin[i][a] = std::clamp(int(std::floor(s[i][a] * m[a])), 0, m[a] - 1);
        bins[binIndex(bin[i])].push_back(int(i));
    }
    pairs_.clear();
    for (std::size_t i = 0; i < n; ++i)
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const Eigen::Vector3i d(dx, dy, dz);
                    Eigen::Vector3i b, wrap;  // the neighbour bin, and the whole cells its index wrapped by
                    for (int a = 0; a < 3; ++a) {
                        const int c = bin[i][a] + d[a];
                        wrap[a] = c < 0 ? -1 : c >= m[a] ? 1 : 0;
                        b[a] = c - wrap[a] * m[a];
                    }
                    for (int j : bins[binIndex(b)]) {
                        if (j <= int(i)) continue;
                        const Eigen::Vector3d img = x[std::size_t(j)] + cell.H * wrap.cast<double>();
                        const double reach = r[i] + r[std::size_t(j)] + skin_;
                        if ((img - x[i]).squaredNorm() >= reach * reach) continue;
                        // j's image at x_j + H wrap meets i: in unwrapped terms n = wrap + k_i - k_j.
                        pairs_.push_back({int(i), j, wrap + k[i] - k[std::size_t(j)]});
                    }
                }
    std::sort(pairs_.begin(), pairs_.end());
    pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());  // fewer than 3 bins: a bin seen twice
}

}  // namespace lsgrain
