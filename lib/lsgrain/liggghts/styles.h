// registerLiggghtsStyles: makes lsgrain's styles known to a LIGGGHTS 3.8 instance:
// pair_style lsgrain (liggghts/pair_lsgrain.h), fix lsgrain/nve (liggghts/fix_lsgrain_nve.h),
// fix lsgrain/walls (liggghts/fix_lsgrain_walls.h), fix lsgrain/cell (liggghts/fix_lsgrain_cell.h)
// and a contact-history fix that also serves pair lsgrain (stock pair gran behaves as before). Call it after `new LAMMPS(...)` and before
// the input runs, as the lsgrain-liggghts driver does; any LIGGGHTS-based program can.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lsgrain {

void registerLiggghtsStyles(LAMMPS_NS::LAMMPS* lmp);

}  // namespace lsgrain
