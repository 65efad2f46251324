#include "lsgrain/liggghts/styles.h"
#include "lsgrain/liggghts/fix_lsgrain_cell.h"
#include "lsgrain/liggghts/fix_lsgrain_nve.h"
#include "lsgrain/liggghts/fix_lsgrain_walls.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "atom.h"
#include "error.h"
#include "fix_contact_history.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"

#include <map>
#include <string>

using namespace LAMMPS_NS;

namespace lsgrain {
namespace {

// Modify::fix_map is private in LIGGGHTS 3.8 (public in LAMMPS). Access checks do not apply to
// the template arguments of an explicit instantiation ([temp.spec] 17.7/6 in C++17), which lets
// us name the member without undefined behaviour.
using FixCreator = Fix* (*)(LAMMPS*, int, char**);
using FixMap = std::map<std::string, FixCreator>;
struct FixMapTag {
    using type = FixMap* Modify::*;
    friend type fixMapMember(FixMapTag);
};
template <typename Tag, typename Tag::type M>
struct ExposeMember {
    friend typename Tag::type fixMapMember(Tag) { return M; }
};
template struct ExposeMember<FixMapTag, &Modify::fix_map>;

// The stock FixContactHistory::init() binds to force->pair_match("gran") and dereferences it,
// NULL for any other pair style. Same storage, migration and restart; our init() for lsgrain.
// The style string stays "contacthistory": Neighbor finds the fix by it.
class FixLsgrainHistory : public FixContactHistory {
public:
    FixLsgrainHistory(LAMMPS* l, int n, char** a) : FixContactHistory(l, n, a) {}
    void init() override
    {
        auto* p = dynamic_cast<PairLsgrain*>(force->pair);
        if (!p) {
            FixContactHistory::init();
            return;
        }
        if (atom->tag_enable == 0) error->all(FLERR, "Contact history requires atoms have IDs");
        pair_gran_ = p;
        computeflag_ = &p->computeflag;
        allocate_pages();
    }
};

Pair* createPair(LAMMPS* l) { return new PairLsgrain(l); }
Fix* createHistory(LAMMPS* l, int n, char** a) { return new FixLsgrainHistory(l, n, a); }
Fix* createNve(LAMMPS* l, int n, char** a) { return new FixLsgrainNve(l, n, a); }
Fix* createWalls(LAMMPS* l, int n, char** a) { return new FixLsgrainWalls(l, n, a); }
Fix* createCell(LAMMPS* l, int n, char** a) { return new FixLsgrainCell(l, n, a); }

}  // namespace

void registerLiggghtsStyles(LAMMPS* lmp)
{
    (*lmp->force->pair_map)["lsgrain"] = &createPair;
    FixMap* fixes = lmp->modify->*fixMapMember(FixMapTag());
    (*fixes)["contacthistory"] = &createHistory;
    (*fixes)["lsgrain/nve"] = &createNve;
    (*fixes)["lsgrain/walls"] = &createWalls;
    (*fixes)["lsgrain/cell"] = &createCell;
}

}  // namespace lsgrain
