// loveWeberStress: the mean stress in a volume from the contact forces (paper Eq. 7, Love-Weber):
//   sigma = (1/V) sum_c f^c (x) l^c,   compression positive,
// over body-body contacts, f^c the force on body a and l^c = x_a - x_b the branch vector between
// the centroids (in a periodic cell, to the image of b that a touches: ContactRecord::shift). With `walls`, body-wall contacts add f (x) (x_a - x_c), x_c the contact point:
// for bodies in equilibrium the sum then equals the walls' mean stress exactly (each body's
// moment balance), while Eq. 7 as printed (no walls) misses the boundary layer's share.
// Units: N, m, m^3 -> Pa.
#pragma once
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/simulation.h"

#include <Eigen/Core>
#include <vector>

namespace lsgrain {

Eigen::Matrix3d loveWeberStress(const std::vector<ContactRecord>& contacts, const std::vector<Body>& bodies, double volume,
                                bool walls = false);

}  // namespace lsgrain
