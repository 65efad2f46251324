// apssCurvature: per-vertex curvature of a mesh from algebraic point set surfaces (APSS,
// Guennebaud & Gross 2007), the estimator the paper used (section 2.1, PyMeshLab's "Colorize
// curvature (APSS)") re-implemented with MeshLab's parameters:
//  - every vertex i gets a radius r_i = d16_i / 2, d16_i the distance to its 16th nearest vertex
//    (itself included); sample i weighs w_i(x) = (1 - |x - p_i|^2 / (s r_i)^2)^4 inside s r_i,
//    s = filterScale;
//  - at a point x the algebraic sphere u0 + u.x + u4 |x|^2 is fitted to the weighted positions
//    and (area-weighted vertex) normals, u4 scaled by the spherical parameter (1: sphere, 0: plane);
//  - each vertex is projected onto the surface: refit at the current position, move the vertex to
//    its closest point on the fitted sphere, until the step is below accuracy x mean radius (or
//    maxIterations);
//  - at the projected point, the gradient g and Hessian H of the MLS potential
//    f(x) = [1, x, |x|^2] . u(x) (u refitted at x, so f's derivatives include the weights') give
//    the shape operator P H P / |g| (P = I - n n^T), whose tangent eigenvalues are k1 >= k2.
// Positive where convex (normals outward). Units: 1/m; r_a = 1/curvature in m (signed).
#pragma once
#include "lsgrain/mesh/mesh.h"
#include "lsgrain/progress.h"

#include <string>
#include <vector>

namespace lsgrain {

struct ApssOptions {
    double filterScale = 10.0;         ///< neighbourhood radius in units of each vertex's radius
    double sphericalParameter = 1.0;   ///< 1: algebraic sphere, 0: plane
    double projectionAccuracy = 1e-4;  ///< of the mean vertex radius
    int maxIterations = 15;            ///< projection iterations
    int radiusNeighbours = 16;         ///< k of the vertex radius estimate
};

/// Throws lsgrain::Error naming the bad option.
void validate(const ApssOptions& options);

enum class CurvatureKind { Mean, Gauss, K1, K2 };
/// "mean", "gauss", "k1", "k2" -> kind; throws lsgrain::Error otherwise.
CurvatureKind curvatureKind(const std::string& name);

struct ApssCurvatures {
    std::vector<double> k1, k2;    ///< principal curvatures, 1/m (k1 >= k2); NaN where undefined
    double meanRadius = 0;         ///< mean vertex radius r_i, m
    /// k1 + k2 (MeshLab's "Mean": 2/R on a sphere), k1 k2 (1/m^2), k1 or k2 of vertex v
    double value(std::size_t v, CurvatureKind kind) const;
};

/// APSS curvatures of every vertex of `mesh` (TBB over vertices; deterministic). Throws
/// lsgrain::Error for fewer vertices than radiusNeighbours, or vertices without spread (all at
/// one point, or each among radiusNeighbours coincident ones: no radius to fit with). Reports
/// progress ("curvature", vertices) and polls callbacks.stop between blocks of vertices: a stop
/// throws Interrupted.
ApssCurvatures apssCurvatures(const Mesh& mesh, const ApssOptions& options = {}, const Callbacks& callbacks = {});

/// Fraction of the vertices with a defined curvature whose mean curvature (k1 + k2) is negative.
double concaveFraction(const ApssCurvatures& c);

}  // namespace lsgrain
