// Contact laws for LS-DEM (paper section 4.1: "a linear spring-viscous damping
// force model"). A law turns a contact's node sums (dem/contact_geometry.h) and the relative
// velocity at the contact point into a force and moment, keeping its per-contact history (the
// incremental tangential spring). Laws are swappable: Simulation holds a ContactLaw.
// Units: N, m, s, kg.
#pragma once
#include "lsgrain/dem/contact_geometry.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lsgrain {

/// Kept per contact across steps.
struct ContactHistory {
    Eigen::Vector3d shear = Eigen::Vector3d::Zero();  ///< tangential spring force on the first body, N (world)
    bool sliding = false;
};

/// What a law returns: forces on the first body (world, N), the total moment about g.centre
/// (N m), the stored elastic energy (J) and the contact's tangent normal stiffness (N/m).
struct ContactForce {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(), tangential = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    double energy = 0, stiffness = 0;
};

class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    /// How nodes are weighted in the geometry sums.
    virtual NodeWeight weight() const = 0;
    /// vRel: velocity of the first body's material point at g.point minus the second's (m/s);
    /// mEff: reduced mass (kg); mu: Coulomb coefficient for this contact; dt: s.
    virtual ContactForce force(const ContactGeometry& g, const Eigen::Vector3d& vRel, double mEff, double mu, double dt,
                               ContactHistory& h) const = 0;
    /// The smallest stiffness one contact can have (N/m), for the time-step limit.
    virtual double minimumStiffness(double smallestNodeArea) const = 0;
};

/// Linear spring + viscous dashpot + Coulomb friction with an incremental tangential spring
/// (rotated into the current tangent plane each step, capped at mu |F_n|).
///  - node:     F_n = kn sum d_i n_i (each penetrating node a spring: the paper's LS-DEM).
///  - traction: F_n = kn_area sum A_i d_i n_i (a pressure kn_area d on each node's area: converges
///              as nodes are refined; a sphere pressed h into a plane gets kn_area pi R h^2).
///  - deepest:  F_n = kn max d_i along the summed normal (one spring per contact, as YADE does).
/// Tangential stiffness ks/kn times the normal tangent stiffness k_t (= kn per node in contact).
/// Damping: c = 2 zeta sqrt(m_eff k_t) on the normal relative velocity: exact restitution
/// e = exp(-pi zeta / sqrt(1 - zeta^2)) for the linear (deepest) law; for node and traction the
/// force grows faster than d and the same zeta gives a restitution independent of the impact speed
/// but not that formula (docs/dem.md). The dashpot may pull near the end of a contact (the
/// classic spring-dashpot, for which the formula holds) unless noAttraction is set; then the
/// contact force ends when k d + c d' reaches 0 and e is higher (Schwager & Poeschel 2007).
struct LinearLawParams {
    enum class Mode { node, traction, deepest } mode = Mode::node;
    double kn = 4e6;        ///< N/m (node, deepest)
    double ks = 4e6;        ///< N/m
    double knArea = 0;      ///< N/m^3 (traction)
    double ksArea = 0;      ///< N/m^3 (traction)
    double dampingRatio = 0;///< zeta in [0, 1)
    /// If > 0: the restitution coefficient in (0, 1] to get, overriding dampingRatio: zeta from
    /// the linear formula in deepest mode, and calibrated for a force growing as d^2 (a curved
    /// surface on a flat or curved one: spheres) in node and traction modes (docs/dem.md).
    double restitution = 0;
    bool noAttraction = false;  ///< clamp the normal force at 0
};

class LinearContactLaw : public ContactLaw {
public:
    /// Throws lsgrain::Error naming a bad parameter.
    explicit LinearContactLaw(const LinearLawParams& p);
    NodeWeight weight() const override;
    ContactForce force(const ContactGeometry& g, const Eigen::Vector3d& vRel, double mEff, double mu, double dt,
                       ContactHistory& h) const override;
    double minimumStiffness(double smallestNodeArea) const override;
    const LinearLawParams& params() const { return p_; }

private:
    LinearLawParams p_;
};

/// zeta giving restitution e in (0, 1] for a linear spring-dashpot (F = k d + c d').
double dampingRatioForRestitution(double e);
/// zeta giving restitution e in (0, 1] for F = K d^2 with c = 2 zeta sqrt(m dF/dd) (the dashpot
/// may pull, as in the law): the 1-D impact integrated by RK4, zeta found by bisection.
double dampingRatioForRestitutionQuadratic(double e);
/// Restitution of that quadratic contact for a given zeta (independent of K, m and speed).
double restitutionQuadratic(double zeta);

}  // namespace lsgrain
