// ServoWall: a stress-controlled wall (the paper's servo-controlled boundaries). Each
// step it sets the wall's velocity along its normal from the stress error,
//   v = alpha (sigma_target - sigma) A / (k_w dt),   |v| <= maxSpeed,
// where k_w is the summed normal stiffness of the contacts on the wall (N/m; at least `minStiffness`
// when nothing touches it): the wall closes the fraction alpha of its force error per step, a gain
// that adapts to how stiff the packing behind it is (as YADE's TriaxialStressController does).
// Positive v moves the wall towards the bodies (compression). Units: Pa, m/s, N/m, s.
#pragma once
#include "lsgrain/dem/wall.h"

namespace lsgrain {

struct ServoWall {
    double target = 0;        ///< Pa, compression positive
    double alpha = 0.05;      ///< fraction of the force error closed per step, (0, 1]
    double maxSpeed = 0.1;    ///< m/s
    double minStiffness = 0;  ///< N/m, used when the wall touches nothing (0: move at maxSpeed)

    /// Sets w.velocity (along w.normal) for the next step of dt; w.area must be set.
    void control(Wall& w, double dt) const;
    /// Throws lsgrain::Error for a bad parameter.
    void validate() const;
};

}  // namespace lsgrain
