// CellServo: the stress control of a periodic cell's axis (YADE's PeriTriaxController, in the
// form of ServoWall): the strain rate that closes the fraction alpha of the stress error per step,
//   rate = -alpha (sigma_target - sigma) / (M dt),   |rate L| <= maxSpeed,
// M the cell's affine modulus along the axis (Simulation::cellModulus; when 0, nothing touches:
// the axis moves at maxSpeed). Negative rates shorten the axis (compression). Units: Pa, 1/s, m/s, m.
#pragma once
#include <Eigen/Core>

namespace lsgrain {

struct CellServo {
    double target = 0;      ///< Pa, compression positive
    double alpha = 0.05;    ///< fraction of the stress error closed per step, (0, 1]
    double maxSpeed = 0.1;  ///< m/s, of one face against the other

    /// The axis's strain rate for the next step of dt, 1/s: its stress sigma (Pa), modulus M (Pa)
    /// and length (m).
    /// (The parameters are the triaxial config's servo ones, checked there and by ServoWall::validate.)
    double strainRate(double sigma, double modulus, double length, double dt) const;
};

/// The triaxial protocol's velocity gradient for the next step of dt (diagonal, 1/s): every axis
/// on `servo` (isotropic compression), or in shear x and y on it and z shortening at axialSpeed
/// (m/s, strain rate x H0, as a top wall would move). stress: the cell's Love-Weber stress (Pa,
/// Eq. 7), modulus: Simulation::cellModulus (Pa), size: the cell's edge lengths (m).
Eigen::Matrix3d triaxialCellGradient(const CellServo& servo, bool shear, double axialSpeed, const Eigen::Matrix3d& stress,
                                     const Eigen::Vector3d& modulus, const Eigen::Vector3d& size, double dt);

/// One contact's share of the cell's affine modulus before the division by the volume (N m):
/// k n_i^2 l_i^2 per axis i, k its stiffness (N/m), n its unit normal, l the branch vector (m).
inline Eigen::Vector3d affineModulusTerm(double k, const Eigen::Vector3d& n, const Eigen::Vector3d& l)
{
    return k * n.cwiseProduct(n).cwiseProduct(l).cwiseProduct(l);
}

}  // namespace lsgrain
