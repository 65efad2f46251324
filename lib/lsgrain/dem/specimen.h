// randomSpecimen: a loose specimen for LS-DEM (paper section 4.2): bodies placed one by one at
// uniformly random positions in a cube centred at the origin, each bounding sphere inside the cube
// and clear of all others (random sequential addition), with uniformly random orientations
// (Shoemake's quaternions), at rest. Deterministic for a seed on every platform. Units: m.
#pragma once
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/shape.h"

#include <functional>
#include <memory>
#include <vector>

namespace lsgrain {

struct SpecimenOptions {
    double box = 0;          ///< cube side, m
    unsigned seed = 1;
    long triesPerBody = 20000;
    /// Called with (placed, total) every 1000 bodies and after the last (the library prints
    /// nothing; the CLI shows a progress line). It may throw to stop (e.g. on Ctrl-C).
    std::function<void(std::size_t, std::size_t)> progress;
};

/// One body per entry of `shapeOfBody` (shape indices), placed in that order. Throws
/// lsgrain::Error when a body finds no free place (naming the count placed and the solid fraction).
std::vector<Body> randomSpecimen(const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& shapeOfBody,
                                 const SpecimenOptions& options);

}  // namespace lsgrain
