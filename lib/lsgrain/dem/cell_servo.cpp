#include "lsgrain/dem/cell_servo.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

double CellServo::strainRate(double sigma, double modulus, double length, double dt) const
{
    if (!(length > 0 && dt > 0)) throw Error("cell servo: the axis length (m) and time step (s) must be positive");
    const double err = target - sigma, cap = maxSpeed / length;
    const double rate = modulus > 0 ? -alpha * err / (modulus * dt) : (err > 0 ? -cap : cap);
    return std::clamp(rate, -cap, cap);
}

Eigen::Matrix3d triaxialCellGradient(const CellServo& servo, bool shear, double axialSpeed, const Eigen::Matrix3d& stress,
                                     const Eigen::Vector3d& modulus, const Eigen::Vector3d& size, double dt)
{
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    for (int a = 0; a < 3; ++a) G(a, a) = servo.strainRate(stress(a, a), modulus[a], size[a], dt);
    if (shear) G(2, 2) = -axialSpeed / size.z();
    return G;
}

}  // namespace lsgrain
