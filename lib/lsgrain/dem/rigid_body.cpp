#include "lsgrain/dem/rigid_body.h"

#include <cmath>

namespace lsgrain {

Eigen::Vector3d angularMomentum(const Body& b, const Eigen::Vector3d& I)
{
    const Eigen::Matrix3d R = b.q.toRotationMatrix();
    return R * I.cwiseProduct(R.transpose() * b.w);
}

double kineticEnergy(const Body& b, double mass, const Eigen::Vector3d& I)
{
    const Eigen::Vector3d wb = b.q.conjugate() * b.w;
    return 0.5 * mass * b.v.squaredNorm() + 0.5 * wb.dot(I.cwiseProduct(wb));
}

void kick(Body& b, double mass, const Eigen::Vector3d& I, const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double halfDt)
{
    b.v += force * (halfDt / mass);
    const Eigen::Vector3d L = angularMomentum(b, I) + torque * halfDt;
    const Eigen::Vector3d Lb = b.q.conjugate() * L;
    b.w = b.q * Lb.cwiseQuotient(I);
}

void dampedKick(Body& b, double mass, const Eigen::Vector3d& I, Eigen::Vector3d F, Eigen::Vector3d T, const Damping& d, double halfDt)
{
    if (d.global > 0) {
        F -= d.global * mass * b.v;
        T -= d.global * angularMomentum(b, I);
    }
    if (d.local > 0)
        for (int k = 0; k < 3; ++k) {
            F[k] -= d.local * std::abs(F[k]) * (b.v[k] > 0 ? 1.0 : b.v[k] < 0 ? -1.0 : 0.0);
            T[k] -= d.local * std::abs(T[k]) * (b.w[k] > 0 ? 1.0 : b.w[k] < 0 ? -1.0 : 0.0);
        }
    kick(b, mass, I, F, T, halfDt);
}

void drift(Body& b, const Eigen::Vector3d& I, double dt)
{
    b.x += b.v * dt;
    // Free rotation: body-frame angular momentum Lb and orientation q; the flow of L_k^2 / (2 I_k)
    // alone rotates the body about its axis k by angle (L_k / I_k) t, so Lb turns the opposite way.
    Eigen::Vector3d Lb = I.cwiseProduct(b.q.conjugate() * b.w);
    auto sub = [&](int k, double h) {
        const double angle = Lb[k] / I[k] * h;
        const Eigen::Quaterniond r(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(k)));
        b.q = b.q * r;
        Lb = r.conjugate() * Lb;
    };
    sub(0, 0.5 * dt);
    sub(1, 0.5 * dt);
    sub(2, dt);
    sub(1, 0.5 * dt);
    sub(0, 0.5 * dt);
    b.q.normalize();
    b.w = b.q * Lb.cwiseQuotient(I);
}

}  // namespace lsgrain
