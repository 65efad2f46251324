#include "lsgrain/dem/periodic_cell.h"

#include "lsgrain/error.h"

#include <Eigen/LU>
#include <cmath>

namespace lsgrain {

PeriodicCell PeriodicCell::box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre)
{
    PeriodicCell c;
    c.H = size.asDiagonal();
    c.origin = centre - 0.5 * size;
    return c;
}

Eigen::Vector3d PeriodicCell::widths() const
{
    // The width across faces a is V / |h_b x h_c| (the face's area).
    const double V = volume();
    Eigen::Vector3d w;
    for (int a = 0; a < 3; ++a) w[a] = V / H.col((a + 1) % 3).cross(H.col((a + 2) % 3)).norm();
    return w;
}

Eigen::Vector3d PeriodicCell::fractional(const Eigen::Vector3d& x) const { return H.partialPivLu().solve(x - origin); }

Eigen::Matrix3d PeriodicCell::stepMap(double dt) const
{
    // exp(A) by its Taylor series: |A| = |L| dt is ~1e-6 in a quasi-static run, where six terms
    // reach the rounding of doubles (the 7th is |A|^7 / 5040).
    const Eigen::Matrix3d A = velocityGradient * dt;
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity(), term = Eigen::Matrix3d::Identity();
    for (int k = 1; k <= 6; ++k) {
        term = term * A / double(k);
        M += term;
    }
    return M;
}

void PeriodicCell::deform(const Eigen::Matrix3d& M)
{
    const Eigen::Vector3d c = centre();
    H = M * H;
    origin = c - 0.5 * H.rowwise().sum();
}

void PeriodicCell::validate() const
{
    if (!H.allFinite() || !origin.allFinite() || !(volume() > 0))
        throw Error("periodic cell: its edge vectors must be finite with a positive volume (m^3), got volume " + num(volume()));
    if (!velocityGradient.allFinite()) throw Error("periodic cell: the velocity gradient must be finite (1/s)");
}

void PeriodicCell::wrap(const Eigen::Matrix3d& Hinv, Eigen::Vector3d& x, Eigen::Vector3i& k) const
{
    const Eigen::Vector3d s = Hinv * (x - origin);
    const Eigen::Vector3i f(int(std::floor(s.x())), int(std::floor(s.y())), int(std::floor(s.z())));
    if (f.isZero()) return;
    x -= H * f.cast<double>();
    k += f;
}

CellStep::CellStep(PeriodicCell& cell, double dt)
    : cell_(cell), flow_(!cell.velocityGradient.isZero()), M_(cell.stepMap(dt)), c_(cell.centre())
{
    // About the centre: the mean flow moves bodies least there, and the node lists' motion check
    // (dem/pair_contact.h) sees absolute motion.
    if (flow_) cell.deform(M_);
    Hinv_ = cell.H.inverse();
}

void CellStep::move(Eigen::Vector3d& x, Eigen::Vector3i& k) const
{
    if (flow_) x = c_ + M_ * (x - c_);
    cell_.wrap(Hinv_, x, k);
}

}  // namespace lsgrain
