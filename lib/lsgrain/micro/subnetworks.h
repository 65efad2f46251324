// Contact subnetworks by contact deviation angle (paper section 5.2, Eq. 8-10).
// Inputs: a contact snapshot (micro/contact_snapshot.h). Each body-body contact has two branches,
// one per body: the centroid-to-contact vector r and the force f on that body. alpha_c is the angle
// between r and that body's outward contact normal (Fig. 12; 0 for a sphere). Branches are grouped
// by alpha_c into `groups` bins of `width` degrees (paper: 8 of 10 deg); the branches above the
// last bin form one more group, reported apart. Per group (compression positive):
//   sigma^j = -(1/V) sum f (x) r                         (Eq. 8b)
// so sum_j sigma^j over all groups, the one above included, is the Love-Weber stress of Eq. 7
// (body contacts only) exactly, up to rounding. p^j = tr(sigma^j)/3 (Eq. 9b); q^j = e1.sigma^j.e1 -
// e3.sigma^j.e3 along the principal directions e1, e3 of the total stress (Eq. 9a: then q = sum
// q^j and Eq. 10 hold exactly; qOwn = sigma1^j - sigma3^j from sigma^j's own eigenvalues is
// reported too). Units: Pa, degrees.
#pragma once
#include "lsgrain/micro/contact_snapshot.h"

#include <Eigen/Core>
#include <vector>

namespace lsgrain {

struct SubnetworkGroup {
    double fromDeg = 0, toDeg = 0;  ///< alpha_c range [from, to); the last group: [from, 180]
    int branches = 0;
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  ///< Pa
    double p = 0, q = 0, qOwn = 0;  ///< Pa
    double weight = 0;              ///< w^j = p^j / p
    double ratio() const { return p != 0 ? q / p : 0; }  ///< q^j / p^j
};

struct Subnetworks {
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  ///< sum of all groups, Pa
    double p = 0, q = 0;                              ///< of sigma (symmetric part), Pa
    std::vector<SubnetworkGroup> groups;              ///< `groups` bins, then the branches above them
    double eq10() const;                              ///< sum_j (q^j/p^j) w^j over every group (= q/p)
    double eq10Binned() const;                        ///< the same without the group above the bins
};

/// The deviation angle (degrees) of a branch r (centroid -> contact) against the body's outward
/// normal at the contact.
double contactDeviationAngle(const Eigen::Vector3d& r, const Eigen::Vector3d& outwardNormal);

/// Throws lsgrain::Error for groups < 1 or a width that is not positive or passes 180 deg.
Subnetworks contactSubnetworks(const ContactSnapshot& s, int groups = 8, double widthDeg = 10);

}  // namespace lsgrain
