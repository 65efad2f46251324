// measureFiles: the `lsgrain shape` batch as a library call. Every input mesh is measured
// (measureMeshFile: load and repair, level set, mass properties, shape indices) in parallel (TBB),
// in input order. A failing input stops the batch with its error (naming the file) unless
// `skipBad`, where it is reported through callbacks.warn ("skipped FILE: problem") and listed; no
// input measured at all is an error. A stop (callbacks.stop) throws Interrupted.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/progress.h"
#include "lsgrain/shape/shape_record.h"

#include <string>
#include <vector>

namespace lsgrain {

struct MeasureFilesOptions {
    ParticleOptions particle;
    MeshLoadOptions load;
    bool skipBad = false;
};

struct MeasureFilesResult {
    std::vector<ShapeRecord> rows;     ///< the inputs measured, in input order
    std::vector<std::string> skipped;  ///< "FILE: problem" of each skipped input
};

MeasureFilesResult measureFiles(const std::vector<std::string>& inputs, const MeasureFilesOptions& options,
                                const Callbacks& callbacks = {});

}  // namespace lsgrain
