// The triaxial test's loose specimen (docs/triaxial.md, Stages 1): the bodies by random sequential
// addition (dem/specimen.h) in a cube of side L centred at the origin, six walls on its faces
// (normals inward), friction 0 for the compression. Errors name the config and the key to change.
#pragma once
#include "lsgrain/dem/simulation.h"
#include "lsgrain/triaxial/triaxial_config.h"

#include <functional>
#include <memory>
#include <vector>

namespace lsgrain {

void placeTriaxialSpecimen(Simulation& sim, const TriaxialConfig& config, const std::vector<std::shared_ptr<const Shape>>& shapes,
                           const std::vector<int>& shapeOfBody, double L, const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace lsgrain
