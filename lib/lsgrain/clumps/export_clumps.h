// exportClumps: the `lsgrain export clumps` batch as a library call. Each input is a mesh (made a
// level set with `particle`), a .vdb (each of its level-set grids; a particle of lsgrain abrade
// holds one per level) or a folder (every .vdb in it, e.g. an lsgrain abrade folder: all particles,
// all levels). Each level set gets a clump (sphereClump), its level set (clumpLevelSet) and its
// fidelity (clumpFidelity), and is written to `outDir` in the chosen formats, named NAME (the file
// stem, plus _GRID when the file holds several grids):
//   csv       NAME_spheres.csv         x_m,y_m,z_m,r_m
//   liggghts  NAME.multisphere, NAME_liggghts.in   template file and its fix particletemplate/multisphere line
//   yade      NAME_yade.py             (yade -n -x NAME_yade.py adds one clump and runs 10 steps)
//   pfc       NAME_pfc.p3dat           clump template create ... pebbles
//   vdb       NAME_clump.vdb           the clump's level set (grid frame), a shape for lsgrain triaxial
// and clumps.csv: per clump the spheres, the rule that stopped it and the errors. Sphere files are
// in the body frame (the clump's centroid at the origin, its principal axes I1 <= I2 <= I3 along
// x, y, z) unless `gridFrame` (the input's own coordinates, m). Batch rule: staged, renamed at the
// end; any failure stops it with one line naming the input, nothing written.
#pragma once
#include "lsgrain/clumps/clump.h"
#include "lsgrain/clumps/clump_fidelity.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/progress.h"

#include <string>
#include <vector>

namespace lsgrain {

struct ExportClumpsOptions {
    ClumpOptions clump;
    ParticleOptions particle;  ///< meshes -> level sets; density of every clump
    MeshLoadOptions load;
    std::vector<std::string> formats{"csv", "liggghts", "yade", "pfc", "vdb"};
    bool gridFrame = false;
};

struct ClumpExportRow {
    std::string name, source, grid;
    double voxel = 0;   ///< m
    Clump clump;        ///< grid frame
    ClumpFidelity fidelity;
    double seconds = 0; ///< wall time of this clump (not written to clumps.csv: it varies)
};

/// Throws lsgrain::Error naming the first unknown format.
void validateClumpFormats(const std::vector<std::string>& formats);

std::vector<ClumpExportRow> exportClumps(const std::vector<std::string>& inputs, const std::string& outDir,
                                         const ExportClumpsOptions& options, const Callbacks& callbacks = {});

/// clumps.csv as exportClumps writes it (header and one row per clump).
std::string clumpTableCsv(const std::vector<ClumpExportRow>& rows);

}  // namespace lsgrain
