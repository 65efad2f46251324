// CellServo: the stress control of a periodic cell's axis (YADE's PeriTriaxController, in the
// form of ServoWall): the strain rate that closes the fraction alpha of the stress error per step,
//   rate = -alpha (sigma_target - sigma) / (M dt),   |rate L| <= maxSpeed,
// M the cell's affine modulus along the axis (Simulation::cellModulus; when 0, nothing touches:
// the axis moves at maxSpeed). Negative rates shorten the axis (compression). Units: Pa, 1/s, m/s, m.
#pragma once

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

}  // namespace lsgrain
