// abradeFiles: the `lsgrain abrade` batch as a library call. Each input (a mesh, or a .vdb level
// set: its first grid) becomes a particle (particle options; `particle.voxelSize` > 0 gives every
// particle that voxel), is abraded to every level (abradeToLevels) and written by
// writeAbrasionOutputs into `outDir`, with the run's table abrasion.csv/json.
// Batch rule (docs/cli.md "Batches"): everything is staged and renamed into place at the end; a
// failing input stops the batch with its error and nothing is written, unless `skipBad`, where it
// is reported through warn and skipped. A stop (callbacks.stop) throws Interrupted, nothing written.
// Checked before any work: options, level names, stems that would collide, outputs that would
// overwrite an input, an output folder that is a file. Inputs run in parallel (TBB).
#pragma once
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/io/abrasion_table.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/progress.h"

#include <string>
#include <vector>

namespace lsgrain {

struct AbradeFilesOptions {
    AbrasionOptions abrasion;
    ParticleOptions particle;      ///< resolution (>= 20 for abrasion) or voxelSize, density, band
    MeshLoadOptions load;          ///< units, repair
    std::string meshFormat = "stl";  ///< stl, obj or ply: one mesh per level
    bool skipBad = false;
};

struct AbradeFilesResult {
    std::vector<AbrasionRow> rows;      ///< every particle's levels, in input order
    std::vector<std::string> written;   ///< stems written
    std::vector<std::string> skipped;   ///< "FILE: problem" of each skipped input
};

AbradeFilesResult abradeFiles(const std::vector<std::string>& inputs, const std::string& outDir,
                              const AbradeFilesOptions& options, const Callbacks& callbacks = {});

}  // namespace lsgrain
