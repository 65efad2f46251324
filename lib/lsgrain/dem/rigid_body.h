// Body and its time integration: a Body is only its state; the shape (mass,
// principal inertia) is shared. Translation: velocity Verlet (kick-drift-kick with the caller's
// force at the half steps). Rotation: the full rigid-body Euler equations in the principal frame,
// integrated by the symplectic splitting of the free rotation into exact rotations about the
// principal axes (McLachlan 1993; Dullweber, Leimkuhler & McLachlan 1997), with the torque as a
// kick of the angular momentum: second order, unit quaternion kept, |L| conserved exactly when
// torque-free. Units: m, s, kg, rad.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lsgrain {

struct Body {
    int shape = 0;                                            ///< index into the shape library
    Eigen::Vector3d x = Eigen::Vector3d::Zero();              ///< centroid, m (world)
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();    ///< body -> world rotation (unit)
    Eigen::Vector3d v = Eigen::Vector3d::Zero();              ///< m/s (world)
    Eigen::Vector3d w = Eigen::Vector3d::Zero();              ///< angular velocity, rad/s (world)
};

/// Angular momentum (world, kg m^2/s) of a body with principal moments I (body axes).
Eigen::Vector3d angularMomentum(const Body& b, const Eigen::Vector3d& I);
/// Kinetic energy (J): translational + rotational.
double kineticEnergy(const Body& b, double mass, const Eigen::Vector3d& I);

/// Half kick: v += F/m dt/2, L += T dt/2 (F, T world; the angular velocity follows from L).
void kick(Body& b, double mass, const Eigen::Vector3d& I, const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double halfDt);

/// Damping of a body's motion, applied to the loads of each half kick.
struct Damping {
    double local = 0;   ///< Cundall's alpha in [0, 1): F_k -= alpha |F_k| sign(v_k), T_k -= alpha |T_k| sign(w_k)
    double global = 0;  ///< 1/s: F -= c m v, T -= c L
};

/// The half kick of every host (Simulation::step, fix lsgrain/nve): F and T (world, every load
/// but damping) are damped, global first, then local, and given to kick().
void dampedKick(Body& b, double mass, const Eigen::Vector3d& I, Eigen::Vector3d force, Eigen::Vector3d torque, const Damping& damping,
                double halfDt);
/// Drift: x += v dt and the free rotation over dt (splitting 1/2, 2/2, 3, 2/2, 1/2 about the body axes).
void drift(Body& b, const Eigen::Vector3d& I, double dt);

}  // namespace lsgrain
