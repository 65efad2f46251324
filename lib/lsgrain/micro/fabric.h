// Fabric tensors and the stress-force-fabric decomposition of q/p (paper Eq. 11).
// Inputs: a contact snapshot; body-body contacts only (as Eq. 7). Per contact: unit normal n
// (b -> a), branch l = x_a - x_b, its length along the normal ell = l.n, the force f on a with
// f_n = f.n and f_t = f - f_n n. Following Ouadfel & Rothenburg (2001) and Guo & Zhao (2013):
//   contact-normal density  E(n) = (1 + A_c:nn)/4pi,          A_c = 15/2 dev<nn>
//   normal force (x length) g_n(n) = g0 (1 + A_n:nn),          A_n = 15/2 dev H_n / g0
//   tangential force        g_t(n) = g0 (A_t n - (A_t:nn) n),  A_t = 5 dev sym H_t / g0
//   branch length           ell(n) = l0 (1 + A_l:nn),          A_l = 15/2 dev H_l / l0
// with H_n = <g_n nn / (1 + A_c:nn)>, H_t = <g_t n / (1 + A_c:nn)>, H_l = <ell nn / (1 + A_c:nn)>,
// g0 = tr H_n, l0 = tr H_l, g = ell f (force times branch length along n). Integrating E g over
// the sphere gives, to second order in the A's (no terms dropped: the products are kept),
//   sigma ~ (N_c g0 / 3V) [I + 2/5 (A_c + A_n) + 3/5 A_t + C] + sigma_s
//   C = 2/35 [(A_c:(A_n - A_t)) I + 2 (A_c A_n + A_n A_c) + 3/2 (A_c A_t + A_t A_c)]
//   sigma_s = (1/V) sum f (x) (l - ell n)   (the branch off the normal: zero for spheres).
// The contributions to q/p (Eq. 11) are each part's deviator along the principal stress
// directions e1, e3 (x -> e1.X.e1 - e3.X.e3), over p of Eq. 7:
//   a_c, a_n, a_t from the linear terms, a_cf from C (the coupling of the contact-normal and
// force distributions), a_s from sigma_s (particle shape). Their sum misses q/p only by the
// parts of the distributions beyond second order (docs/micro.md). The scalar anisotropies
// abar = sign(A:s) sqrt(3/2 A:A) (s the stress deviator) are reported too; for axisymmetric
// loading abar = A_1 - A_3 and a_c = 2/5 abar_c (N_c g0 / 3Vp), etc. Units: N, m, Pa.
#pragma once
#include "lsgrain/micro/contact_snapshot.h"

#include <Eigen/Core>

namespace lsgrain {

struct Anisotropy {
    int contacts = 0;                                     ///< body-body contacts used
    Eigen::Matrix3d phi = Eigen::Matrix3d::Zero();        ///< <n n>
    Eigen::Matrix3d Ac = Eigen::Matrix3d::Zero(), An = Eigen::Matrix3d::Zero(), At = Eigen::Matrix3d::Zero(),
                    Al = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
    double g0 = 0;  ///< N m
    double l0 = 0;  ///< m
    double abar_c = 0, abar_n = 0, abar_t = 0, abar_l = 0;  ///< scalar anisotropies
    double a_c = 0, a_n = 0, a_t = 0, a_cf = 0, a_s = 0;    ///< contributions to q/p (Eq. 11)
    double qOverP = 0;                                      ///< of Eq. 7, for comparison
    double sum() const { return a_c + a_n + a_t + a_cf + a_s; }
};

Anisotropy anisotropy(const ContactSnapshot& s);

/// sign(A:s) sqrt(3/2 A:A) for a deviatoric A, the sign from the deviator s (0 if s = 0: +).
double scalarAnisotropy(const Eigen::Matrix3d& A, const Eigen::Matrix3d& s);

}  // namespace lsgrain
