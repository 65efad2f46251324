// Simulation: the LS-DEM engine (paper section 4.1). Shapes are shared, bodies are state,
// walls are planes under external control; a ContactLaw gives the forces. One step() is velocity
// Verlet (dem/rigid_body.h): half kick, drift, forces at the new positions, half kick. Forces are
// computed per contact in parallel (TBB; dem/pair_contact.h, the same code LIGGGHTS runs) and summed onto bodies serially in the contact list's
// fixed order, so trajectories are bit-identical whatever the thread count. In a periodic cell
// (setPeriodicCell) bodies meet their neighbours' images across the faces and follow the cell's
// homogeneous deformation.
// Units: SI (m, s, kg, N, J).
#pragma once
#include "lsgrain/dem/broad_phase.h"
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/contact_record.h"
#include "lsgrain/dem/contact_side.h"
#include "lsgrain/dem/pair_contact.h"
#include "lsgrain/dem/periodic_broad_phase.h"
#include "lsgrain/dem/periodic_cell.h"
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/shape.h"
#include "lsgrain/dem/wall.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <vector>

namespace lsgrain {

struct SimulationOptions {
    double dt = 0;                                   ///< s; 0 = 0.2 sqrt(m_min / k_min) (timeStepFactor)
    double timeStepFactor = 0.2;                     ///< f in dt = f sqrt(m_min / k_min), used when dt = 0
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); ///< m/s^2
    double friction = 0;                             ///< Coulomb mu between bodies
    double localDamping = 0;                         ///< Cundall's alpha in [0, 1): F_i -= alpha |F_i| sign(v_i)
    double globalDamping = 0;                        ///< 1/s: F -= c m v, T -= c I w
    double skin = 0;                                 ///< broad-phase Verlet skin, m; 0 = 0.1 x smallest bounding radius
    double nodeMargin = 0;                           ///< per-contact node-list margin, m; 0 = 1 voxel of the finest shape
    double initialOverlap = 0.05;                    ///< allowed initial overlap / smaller bounding radius
    double maxOverlap = 0.25;                        ///< blow-up: overlap / smaller bounding radius
    /// true: a pair is evaluated both ways and averaged (dem/contact_geometry.h). false: only the
    /// nodes of one body against the other's level set (YADE's rule; half the node samples): the
    /// body with the smaller bounding radius, ties broken by the lexicographically smaller
    /// centroid, so the choice never depends on the body order.
    bool bothDirections = true;
};

class Simulation {
public:
    /// Throws lsgrain::Error for a bad option or an empty shape list.
    Simulation(std::vector<std::shared_ptr<const Shape>> shapes, std::shared_ptr<const ContactLaw> law,
               const SimulationOptions& options = {});

    int addBody(const Body& b);   ///< Throws for a bad shape index or non-finite state.
    /// A shape added to the library (e.g. a fragment's, breakage/): its index. Throws for a null one.
    int addShape(std::shared_ptr<const Shape> shape);
    /// Body i replaced by `pieces` (a broken grain's fragments, breakage/fragment_body.h): i becomes
    /// pieces[0], the rest are appended in order (other bodies keep their indices). Each touching
    /// contact of i goes to the piece deepest at its point with its tangential spring (kept where
    /// the rebuilt broad phase still pairs them; node lists afresh), the others are dropped; the broad phase rebuilds, and
    /// the forces are stale until computeForces() or the next step (call computeForces() before
    /// save()). In a periodic cell the pieces keep i's image count. A piece lowers dt to at most
    /// timeStepFactor x 2/omega of one contact of the smallest stiffness at its bounding radius
    /// (omega^2 = k (1/m + r^2/I_min); the bound the first step's dt meets for a sphere): a light or
    /// flat fragment needs a shorter step than the grains. Throws lsgrain::Error for an empty list,
    /// a bad shape index or a non-finite state.
    void replaceBody(int i, const std::vector<Body>& pieces);
    int addWall(const Wall& w);   ///< Throws for a non-unit or non-finite normal.

    /// Advances one step. Throws lsgrain::Error on a blow-up (overlap beyond maxOverlap, a node
    /// deep inside another body, a non-finite state, a contact too stiff for dt), on initial
    /// overlaps beyond initialOverlap, and for dt above the stability limit of one contact of the
    /// smallest stiffness at a body's bounding radius (2/omega, omega^2 = k (1/m + r^2/I_min)).
    void step();
    void run(long steps);

    double dt() const { return dt_; }
    double nodeMargin() const { return margin_; }  ///< m, the node lists' margin (set with dt at the start)
    double time() const { return time_; }
    long steps() const { return steps_; }
    const std::vector<std::shared_ptr<const Shape>>& shapes() const { return shapes_; }
    const Shape& shape(int i) const { return *shapes_[std::size_t(i)]; }
    const std::vector<Body>& bodies() const { return bodies_; }
    Body& body(int i) { forcesValid_ = false; return bodies_[std::size_t(i)]; }
    const std::vector<Wall>& walls() const { return walls_; }
    Wall& wall(int i) { return walls_[std::size_t(i)]; }
    const std::vector<ContactRecord>& contacts() const { return records_; }
    const Eigen::Vector3d& force(int i) const { return F_[std::size_t(i)]; }   ///< N, contacts only, last step
    const Eigen::Vector3d& torque(int i) const { return T_[std::size_t(i)]; }  ///< N m, contacts only
    double kineticEnergy() const;      ///< J
    double elasticEnergy() const { return elastic_; }  ///< J, in the contact springs (last step)
    double potentialEnergy() const;    ///< J, gravity
    long nodeSamples() const { return samples_; }      ///< node checks in the last force pass
    long pairChecks() const { return pairs_; }         ///< pairs from the broad phase, last pass
    long nodeListBuilds() const { return nodeListBuilds_; } ///< contacts whose node lists were rebuilt, last pass
    std::size_t memoryBytes() const;   ///< bodies, contacts and node lists (not the shapes)
    /// s: the largest dt the last force pass's contacts allow, min over bodies of 2 / omega_i with
    /// omega_i^2 = (sum of its contact stiffnesses) (1/m + r^2/I_min), the bound a step checks;
    /// +infinity when no body touches. Valid after computeForces() or step().
    double stableTimeStep() const;

    /// Makes the run periodic in `cell` (before the first step, no walls): bodies are wrapped into
    /// it and meet the images of their neighbours across its faces. Body::v is then the velocity
    /// relative to the cell's mean flow (the total velocity is v + cell().flow(x)); each step maps
    /// positions and the cell by exp(L dt) (dem/periodic_cell.h) after the bodies' own drift.
    /// Throws lsgrain::Error for a bad cell, walls, or a started run; the first step throws when
    /// the cell is narrower than the minimum-image width (dem/periodic_broad_phase.h).
    void setPeriodicCell(const PeriodicCell& cell);
    bool periodic() const { return periodic_; }
    const PeriodicCell& cell() const { return cell_; }
    /// The cell's velocity gradient L from the next step on, 1/s.
    void setVelocityGradient(const Eigen::Matrix3d& L);
    /// Whole cells each body has crossed: its unwrapped position is x + H k.
    const std::vector<Eigen::Vector3i>& images() const { return images_; }
    /// Pa, per axis a: (1/V) sum over body contacts of k_n n_a^2 l_a^2, the stress change per
    /// unit affine strain of the springs (last step; a stiffness for a cell servo). Periodic only.
    const Eigen::Vector3d& cellModulus() const { return modulus_; }

    /// Recomputes the forces now (after the caller changed bodies or walls).
    void computeForces();
    /// Coulomb mu between bodies from now on (e.g. 0 during compression, 0.5 in shear).
    void setFriction(double mu);
    double friction() const { return o_.friction; }

    /// The state another engine computed (e.g. LIGGGHTS, triaxial/triaxial_engine.h): bodies (the
    /// same count and shapes), walls with their forces, the touching contacts, the clock and the
    /// elastic energy. This Simulation then mirrors it for what reads state (recorders, stresses,
    /// snapshots); its own contact list is cleared. Throws lsgrain::Error for a body count,
    /// shape or wall count that differs.
    void adoptState(const std::vector<Body>& bodies, const std::vector<Wall>& walls, std::vector<ContactRecord> contacts, long steps,
                    double time, double elasticEnergy);
    /// In a periodic cell, before adoptState: the engine's cell, the bodies' image counts and the
    /// cell's affine modulus (cellModulus). Throws lsgrain::Error when not periodic or for a count
    /// or cell that does not fit.
    void adoptCell(const PeriodicCell& cell, const std::vector<Eigen::Vector3i>& images, const Eigen::Vector3d& modulus);

    /// The whole dynamic state (bodies, walls, contact histories and node lists, forces, broad
    /// phase, clock): a Simulation built with the same shapes, law and options that load()s it
    /// continues bit-identically. Binary, this machine's byte order; load() throws lsgrain::Error
    /// for another format version or a truncated stream.
    void save(std::ostream& out) const;
    void load(std::istream& in);

private:
    void checkLoadedState() const;  // throws "simulation state: corrupt (...)" for a state no run reaches
    /// 1/s^2: omega^2 = k (1/m + r^2/I_min) of a body of `s` held by stiffness k (N/m) at its bounding
    /// radius (translation and the rotation it can drive); dt < 2/omega keeps it stable.
    static double omega2(const Shape& s, double k);
    struct Contact : NodeCache {                   // the node lists: dem/pair_contact.h
        int a = 0, b = 0;                          // b: a body or a wall side (contact_side.h)
        Eigen::Vector3i n = Eigen::Vector3i::Zero();  // periodic: b's image H n (unwrapped, periodic_broad_phase.h)
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // m, b's image from b's wrapped position (last evaluation)
        ContactHistory history;
        ContactEvaluation eval;                    // last evaluation
    };
    void validateStart();
    void updateContactList();
    void evaluate(Contact& c, double dt) const;
    void forces(double dt);
    double bodyOmega2(std::size_t i) const;  // 1/s^2, body i on its contacts' stiffness (last pass)
    void deformCell();  // periodic: the flow's step and the wrap into the cell
    std::vector<Contact> handedOver(int i, const std::vector<Body>& pieces) const;  // replaceBody's contacts for the pieces

    std::vector<std::shared_ptr<const Shape>> shapes_;
    std::shared_ptr<const ContactLaw> law_;
    SimulationOptions o_;
    std::vector<Body> bodies_;
    std::vector<Wall> walls_;
    std::vector<Contact> contacts_;
    std::vector<Eigen::Vector3d> F_, T_;
    std::vector<ContactRecord> records_;
    std::vector<Eigen::Vector3d> wallPoint0_, wallNormal0_;
    std::vector<Pose> poses_;
    std::vector<double> stiffness_, radii_;
    std::vector<Eigen::Vector3d> centres_;
    BroadPhase broad_{1.0};
    PeriodicBroadPhase pbroad_{1.0};
    PeriodicCell cell_;
    std::vector<Eigen::Vector3i> images_;
    Eigen::Vector3d modulus_ = Eigen::Vector3d::Zero();
    bool periodic_ = false;
    double dt_ = 0, time_ = 0, elastic_ = 0, margin_ = 0;
    long steps_ = 0, samples_ = 0, pairs_ = 0, nodeListBuilds_ = 0;
    bool forcesValid_ = false, started_ = false;
};

}  // namespace lsgrain
