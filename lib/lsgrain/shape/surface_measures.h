// surfaceMeasures: surface area and the rotational resistance angle alpha_p (Eq. 1) of a closed,
// outward-wound triangle mesh. alpha_p = (1/A) sum_t A_t * angle(n_t, c_t - centroid), the angle
// between each triangle's outward normal and the centroid-to-triangle-centre vector, in degrees
// (one-point quadrature per triangle: the iso-surface triangles are voxel-sized).
// Input: mesh (m), body centroid (m), optional per-triangle outward unit normals (e.g. the level
// set's gradient; default: the triangles' own). Output: area (m^2), alpha_p (degrees).
#pragma once
#include "lsgrain/mesh/mesh.h"

namespace lsgrain {

struct SurfaceMeasures {
    double area = 0.0;       ///< m^2
    double alphaPDeg = 0.0;  ///< degrees
};

SurfaceMeasures surfaceMeasures(const Mesh& mesh, const Eigen::Vector3d& centroid,
                                const std::vector<Eigen::Vector3d>* normals = nullptr);

}  // namespace lsgrain
