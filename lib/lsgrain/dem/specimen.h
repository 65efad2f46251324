// randomSpecimen: a loose specimen for LS-DEM (issue 6, item 2): bodies placed one by one at
// uniformly random positions in a cube centred at the origin, each bounding sphere inside the cube
// and clear of all others (random sequential addition), with uniformly random orientations
// (Shoemake's quaternions), at rest. Deterministic for a seed on every platform. Units: m.
#pragma once
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/shape.h"

#include <memory>
#include <vector>

namespace lsgrain {

struct SpecimenOptions {
    double box = 0;          ///< cube side, m
    unsigned seed = 1;
    long triesPerBody = 20000;
};

/// One body per entry of `shapeOfBody` (shape indices), placed in that order. Throws
/// lsgrain::Error when a body finds no free place (naming the count placed and the solid fraction).
std::vector<Body> randomSpecimen(const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& shapeOfBody,
                                 const SpecimenOptions& options);

}  // namespace lsgrain
