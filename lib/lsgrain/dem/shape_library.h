// loadShapeLibrary: the LS-DEM shapes of a triaxial test from files: meshes become level
// sets (particle.h, `resolution` voxels per D_eq), .vdb files give their level set named `grid`
// (e.g. "A30.0" from lsgrain abrade; "" = the first). Every shape is scaled by `scale` (values and
// voxel size), or file i by scales[i] where scales is given, and gets `nodes` surface nodes. Errors name the file (unreadable, no such grid,
// empty, not a level set). Units: m, kg/m^3.
#pragma once
#include "lsgrain/dem/shape.h"
#include "lsgrain/mesh/units.h"

#include <memory>
#include <string>
#include <vector>

namespace lsgrain {

struct ShapeLibraryOptions {
    std::string grid;
    double scale = 1, density = kDefaultDensity;
    std::vector<double> scales;  ///< per file, in the files' order (empty: scale for every file)
    int nodes = 2000, resolution = 50;
    LengthUnit units = LengthUnit::m;
};

std::vector<std::shared_ptr<const Shape>> loadShapeLibrary(const std::vector<std::string>& files, const ShapeLibraryOptions& options);

/// Median volume-equivalent diameter (m) of the shapes, weighted by how many bodies use each.
double medianDiameter(const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& shapeOfBody);

}  // namespace lsgrain
