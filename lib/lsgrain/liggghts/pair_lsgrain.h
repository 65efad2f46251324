// PairLsgrain: LS-DEM contacts between level-set bodies inside LIGGGHTS 3.8.
// It calls lib/lsgrain/dem/pair_contact.h, the same code as our Simulation: one copy of the
// physics. Bodies are atoms of `atom_style hybrid granular ellipsoid`: x, v, the ellipsoid
// bonus's quaternion (body -> world, LIGGGHTS order w x y z), omega (world angular velocity,
// rad/s); the atom type names the shape (type t = line t of the library file). `radius` is the
// broad phase: at least the shape's bounding radius. With set_atoms yes (the default) every run's
// set-up gives each atom its shape's bounding radius and mass (density x volume).
//   pair_style lsgrain library FILE density RHO nodes N law node|traction|deepest kn K ks K
//              [kn_area K ks_area K] [restitution E | damping_ratio Z] [no_attraction yes|no]
//              [friction MU] [both_directions yes|no] [margin M] [grid NAME] [scale S] [set_atoms yes|no]
//   pair_coeff * *
// Units: SI (units si): m, kg/m^3, N/m, N/m^3, s. Needs `newton off`, `communicate single vel yes`.
// Kept per contact: the tangential spring and the sliding flag (4 doubles, the lower tag's
// orientation, newtonflag 0) in LIGGGHTS's contact-history fix; the node lists in a rank-local
// cache keyed by the two tags (dem/pair_contact.h says why). Re-issuing pair_style lsgrain with
// the same library changes the law (e.g. friction 0 -> 0.5 between stages) and keeps both.
// With fix lsgrain/cell (a periodic cell) each pass first sends every ghost its owner's own
// position (forward communication): a pair is evaluated with the lower tag at its own position
// and the other body at its own plus the cell's H times their image difference, and velocities
// are fluctuations plus the cell's mean flow, Simulation::evaluate's arithmetic on both ranks of
// a pair, whichever of them is the ghost.
#pragma once
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/contact_record.h"
#include "lsgrain/dem/pair_contact.h"
#include "lsgrain/dem/shape.h"

#include "pair.h"

namespace LAMMPS_NS {
class AtomVecEllipsoid;
}

namespace lsgrain {
class FixLsgrainCell;
}

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace lsgrain {

/// What pair_style lsgrain's arguments say (liggghts/pair_lsgrain.cpp parses them).
struct LiggghtsPairSettings {
    std::string library, grid;
    double density = 0, scale = 1, margin = 0;
    int nodes = 0;
    LinearLawParams law;
    double friction = 0;
    bool bothDirections = true;
    bool setAtoms = true;
};

/// Parses the arguments (liggghts/pair_settings.cpp); throws lsgrain::Error naming the bad or unknown keyword.
LiggghtsPairSettings parsePairSettings(const std::vector<std::string>& args);

/// The arguments parsePairSettings reads back to `s`, every number bit for bit: the one writer of
/// pair_style lsgrain's text (a host's command, the restart record's friction). The text is the
/// pair's channel because LIGGGHTS rebuilds a pair from it (read_restart).
std::vector<std::string> pairSettingsArguments(const LiggghtsPairSettings& s);

/// x as "%.17g", which strtod reads back as the same double.
std::string exactNumber(double x);

/// The shape files a library file lists (one per line, relative to its folder; '#' comments).
/// Throws lsgrain::Error naming the file and line.
std::vector<std::string> readShapeLibraryFile(const std::string& path);

class PairLsgrain : public LAMMPS_NS::Pair {
public:
    explicit PairLsgrain(LAMMPS_NS::LAMMPS* lmp);
    ~PairLsgrain() override;
    void compute(int eflag, int vflag) override;
    void settings(int narg, char** arg) override;
    void coeff(int narg, char** arg) override;
    void init_style() override;
    void init_list(int id, LAMMPS_NS::NeighList* list) override;
    double init_one(int i, int j) override;
    void write_restart(FILE* fp) override;
    void read_restart(FILE* fp, const int major, const int minor) override;
    void* extract(const char* name, int& dim) override;
    int pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
    void unpack_comm(int n, int first, double* buf) override;

    const std::vector<std::shared_ptr<const Shape>>& shapes() const { return shapes_; }
    const Shape& shapeOfType(int type) const { return *shapes_[std::size_t(type - 1)]; }
    const ContactLaw& law() const { return *law_; }
    const LiggghtsPairSettings& params() const { return s_; }
    double margin() const { return margin_; }
    /// The body of local or ghost atom i (state from the atom arrays).
    Body body(int i) const;

    /// Coulomb mu between bodies from now on (kept in restart files).
    void setFriction(double mu);

    /// A run's setup computes nothing (fix lsgrain/nve's keepForces puts the last step's back).
    bool skipSetup = false;

    /// One contact's force and torque on a local atom. With deferSums (fix lsgrain/nve sets it),
    /// the pair and fix lsgrain/walls queue them and fix lsgrain/nve adds them up in our engine's
    /// order (Simulation::forces: the sorted contact list): partners of lower tag ascending, then
    /// walls 5 to 0, then higher tags. Every rank then sums the same numbers in the same order:
    /// the trajectory is bit-identical whatever the number of ranks, and equals our engine's.
    struct Load {
        int atom;
        long key;  ///< order among the atom's contacts: loadKey()
        double f[3], t[3];
    };
    static long loadKey(int ownTag, int partnerTag) { return 16L * partnerTag; }
    static long wallKey(int ownTag, int wall) { return 16L * ownTag + 1 + (5 - wall); }
    void addLoad(int atom, long key, const Eigen::Vector3d& f, const Eigen::Vector3d& t);
    /// Adds the queued loads to f and torque (in the order above) and empties the queue.
    void sumLoads();
    bool deferSums = false;
    int computeflag = 0;  ///< read by the contact-history fix, as PairGran's
    long contactsLast = 0, samplesLast = 0, rebuildsLast = 0;  ///< last compute: touching pairs, node samples, list rebuilds
    /// Last compute's touching contacts whose first body (the lower tag) is local: body k is
    /// tag k + 1; and their elastic energy (J).
    std::vector<ContactRecord> records;
    double elasticEnergy = 0;
    /// In a periodic cell, per record: a's position, b's own (before the shift; m) and the
    /// contact's affineModulusTerm (N m), for fix lsgrain/cell's sums.
    struct CellTerm {
        double xa[3], xb[3], modulus[3];
    };
    std::vector<CellTerm> cellTerms;

private:
    struct CachedNodes {
        NodeCache nodes;
        long used = 0;
    };
    void allocate();
    void apply(const std::vector<std::string>& args);
    void checkAtoms();
    Eigen::Vector3i imageOf(int i) const;  // periodic: which image of its owner atom i is (0 for local atoms)

    LiggghtsPairSettings s_;
    std::vector<std::string> args_;
    std::vector<std::shared_ptr<const Shape>> shapes_;
    std::shared_ptr<const ContactLaw> law_;
    double margin_ = 0, maxRadius_ = 0;
    std::unordered_map<std::uint64_t, CachedNodes> cache_;
    std::vector<Load> loads_;
    mutable const LAMMPS_NS::AtomVecEllipsoid* ellipsoids_ = nullptr;  // the hybrid style's ellipsoid part (body())
    long pass_ = 0;
    FixLsgrainCell* cell_ = nullptr;
    std::vector<Eigen::Vector3d> own_;  // periodic: each local and ghost atom's owner's position (m)
};

}  // namespace lsgrain
