// sphereCandidates: the centres the placement may choose, the medial voxels of the interior
// distance transform: interior voxels whose inscribed ball (radius -phi) is at least `minRadius`
// voxels and is not (nearly) inside a neighbour's ball, i.e. no 26-neighbour n has
// r_n >= r_v + ridge |n - v| (ridge < 1 tolerates the lattice's directions; ridge = 1 keeps only balls
// contained in no neighbour's: the discrete medial axis, cf. Bradshaw & O'Sullivan, ACM ToG 23 (2004)).
// Order: the field's (x fastest), so the choice is deterministic.
#pragma once
#include "lsgrain/clumps/dense_field.h"

#include <vector>

namespace lsgrain {

struct SphereCandidate {
    int i = 0, j = 0, k = 0;  ///< index in the field
    float r = 0.0f;           ///< radius, voxels
};

std::vector<SphereCandidate> sphereCandidates(const DenseField& distance, double voxel, double minRadius, double ridge = 0.8);

}  // namespace lsgrain
