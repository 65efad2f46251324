// studyFiles: the `lsgrain study shapes` batch as a library call. Every input (a mesh file; a
// folder stands for its .stl .obj .ply .off files, sorted) becomes a particle (particle options),
// is abraded to every level and measured at each (studyParticle: shape indices, APSS asperity
// radii), in parallel (TBB); then writeStudyOutputs writes the tables, meshes and settings.json
// into `outDir` together, with grading.csv when a grading file is given.
// Checked before any work: options, levels, the grading file, stems that would collide, an output
// folder that is a file. All or nothing: a failing input stops the batch with its error (naming
// the file) and nothing is written; a stop (callbacks.stop) throws Interrupted, nothing written.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/progress.h"
#include "lsgrain/study/shape_study.h"

#include <string>
#include <vector>

namespace lsgrain {

struct StudyFilesOptions {
    StudyOptions study;          ///< levels, APSS, Firey options (study.density is set from particle.density)
    ParticleOptions particle;
    MeshLoadOptions load;
    std::string gradingFile;     ///< "" or a grading limits CSV (study/grading.h)
};

struct StudyFilesResult {
    std::vector<std::string> inputs;  ///< the files studied, folders expanded
    std::size_t levels = 0;           ///< per particle, the fresh one included
};

/// Files as given; folders expand to their meshes (.stl .obj .ply .off), sorted. Throws
/// lsgrain::Error for a folder that holds none.
std::vector<std::string> expandMeshInputs(const std::vector<std::string>& inputs);

StudyFilesResult studyFiles(const std::vector<std::string>& inputs, const std::string& outDir, const StudyFilesOptions& options,
                            const Callbacks& callbacks = {});

}  // namespace lsgrain
