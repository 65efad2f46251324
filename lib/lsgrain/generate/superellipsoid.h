// superellipsoidMesh: closed triangle mesh of the superellipsoid
//   (|x/a|^(2/e1) + |y/b|^(2/e1))^(e1/e2) + |z/c|^(2/e2) = 1
// (Barr 1981; YADE's levelSetBody('superellipsoid') with epsilons (e1, e2)), from its parametric
// form on a latitude-longitude grid, outward wound. Input: half-extents (a, b, c), m; e1, e2 in
// (0, 2]; `segments` around the equator (rows = segments / 2). Output: Mesh, m.
#pragma once
#include "lsgrain/mesh/mesh.h"

namespace lsgrain {

/// Throws lsgrain::Error for non-positive extents, epsilons outside (0, 2] or segments < 8.
Mesh superellipsoidMesh(const Eigen::Vector3d& halfExtents, double e1, double e2, int segments = 256);

}  // namespace lsgrain
