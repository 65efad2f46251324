// PairLsgrain: LS-DEM contacts between level-set bodies inside LIGGGHTS 3.8 (issue 16 item 1).
// It calls lib/lsgrain/dem/pair_contact.h, the same code as our Simulation: one copy of the
// physics. Bodies are atoms of `atom_style hybrid granular ellipsoid`: x, v, the ellipsoid
// bonus's quaternion (body -> world, LIGGGHTS order w x y z), omega (world angular velocity,
// rad/s); the atom type names the shape (type t = line t of the library file). `radius` is the
// broad phase: it must be at least the shape's bounding radius.
//   pair_style lsgrain library FILE density RHO nodes N law node|traction|deepest kn K ks K
//              [kn_area K ks_area K] [restitution E | damping_ratio Z] [no_attraction yes|no]
//              [friction MU] [both_directions yes|no] [margin M] [grid NAME] [scale S]
//   pair_coeff * *
// Units: SI (units si): m, kg/m^3, N/m, N/m^3, s. Needs `newton off`, `communicate single vel yes`.
// Kept per contact: the tangential spring and the sliding flag (4 doubles, the lower tag's
// orientation, newtonflag 0) in LIGGGHTS's contact-history fix; the node lists in a rank-local
// cache keyed by the two tags (dem/pair_contact.h says why). Re-issuing pair_style lsgrain with
// the same library changes the law (e.g. friction 0 -> 0.5 between stages) and keeps both.
#pragma once
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/pair_contact.h"
#include "lsgrain/dem/shape.h"

#include "pair.h"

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
};

/// Parses the arguments; throws lsgrain::Error naming the bad or unknown keyword.
LiggghtsPairSettings parsePairSettings(const std::vector<std::string>& args);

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

    const std::vector<std::shared_ptr<const Shape>>& shapes() const { return shapes_; }
    const Shape& shapeOfType(int type) const { return *shapes_[std::size_t(type - 1)]; }
    const ContactLaw& law() const { return *law_; }
    const LiggghtsPairSettings& params() const { return s_; }
    double margin() const { return margin_; }
    /// The body of local or ghost atom i (state from the atom arrays).
    Body body(int i) const;

    int computeflag = 0;  ///< read by the contact-history fix, as PairGran's
    long contactsLast = 0, samplesLast = 0, rebuildsLast = 0;  ///< last compute: touching pairs, node samples, list rebuilds

private:
    struct CachedNodes {
        NodeCache nodes;
        long used = 0;
    };
    void allocate();
    void apply(const std::vector<std::string>& args);
    void checkAtoms();

    LiggghtsPairSettings s_;
    std::vector<std::string> args_;
    std::vector<std::shared_ptr<const Shape>> shapes_;
    std::shared_ptr<const ContactLaw> law_;
    double margin_ = 0, maxRadius_ = 0;
    std::unordered_map<std::uint64_t, CachedNodes> cache_;
    long pass_ = 0;
};

}  // namespace lsgrain
