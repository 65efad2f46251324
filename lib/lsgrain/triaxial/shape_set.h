// readShapeSet: a shape-set file, the shapes of a specimen with a size factor each (e.g. real
// stones scaled to a grading: scripts/make_shape_set.py), named by a triaxial config's
// `[shapes] set = "FILE"`. CSV with a header naming at least `file` and `scale`:
//   file,scale[,more columns, ignored]
//   ../../../shared/data/scans/stonepacking-3d/stones/stone_000.obj,0.0123
// `file` relative to the set file's folder (or absolute; meshes or .vdb files), `scale` the
// stone's factor (> 0, applied after shapes.units). '#' lines and blank lines are skipped.
// Throws lsgrain::Error "SET: line N: problem" for an unreadable or empty set, a missing column,
// a missing file or a scale that is not a positive number.
#pragma once
#include <string>
#include <vector>

namespace lsgrain {

struct ShapeSet {
    std::vector<std::string> files;  ///< absolute, in the file's order
    std::vector<double> scales;      ///< one per file
};

ShapeSet readShapeSet(const std::string& path);

}  // namespace lsgrain
