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
