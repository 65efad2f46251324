// generateBallast: synthetic railway-ballast particles (angular, convex up to a small roughness)
// as closed triangle meshes, for tests and demonstrations without scanned stones.
//
// Input: BallastOptions (count, seed, diameter range in m, shape controls).
// Output: `count` BallastParticle, each a Mesh in metres (closed, welded, outward wound, volume
// centroid at the origin, ellipsoid axes along x, y, z: longest along x, shortest along z) and its
// volume-equivalent diameter deq = (6V/pi)^(1/3), m, where V = signedVolume(mesh).
// Throws lsgrain::Error on invalid options (count < 0, dMin <= 0, dMax < dMin, diameters outside
// the particle sizes loadMesh accepts (kMinParticleDiameter..kMaxParticleDiameter), planes < 0,
// subdivisions outside 0..6, roughness outside 0..0.1).
//
// Method, per particle:
//  1. D_eq = sampleGradingDiameter(u, dMin, dMax), u uniform in [0,1).
//  2. Ellipsoid with semi-axes (1, E, E F), E and F uniform in [0.55, 1] (elongation I/L and
//     flakiness S/I). A box 1.1 times its bounding box is clipped by `planes` half-spaces
//     n.x <= f h(n): n a random unit direction, h the ellipsoid's support function, f uniform in
//     [0.85, 1]. The clipping is exact (polygon faces, cap polygons on each plane).
//  3. Each face is fan-triangulated about its vertex mean (n triangles per n-gon), then every
//     triangle is split in four `subdivisions` times by its edge midpoints, shared between
//     neighbours: the mesh stays watertight and welded.
//  4. Each vertex moves along its ray from the centroid by a smooth field: 6..10 bumps
//     (1 - r^2/R^2)^3 of support R = 0.75 D (close to a Gaussian of sigma 0.3 D) and signed
//     amplitude <= roughness D, the sum scaled down if needed so |displacement| <= roughness D.
//     The field is continuous, so edges and corners stay sharp; the result is checked to stay
//     star-shaped about the centroid (halving the field otherwise), so it cannot self-intersect.
//  5. Translated so its volume centroid is the origin, scaled so its D_eq is the drawn one.
//
// Determinism: a master std::mt19937_64(seed) gives one seed per particle (so particle i does not
// depend on `count`); uniforms are built from the raw 64-bit output, directions by rejection, so
// the random stream is the same on every platform. The geometry uses + - * / sqrt only, except
// std::log/std::pow in the grading and std::cbrt for D_eq (libm-dependent in the last bit); a
// given build gives bit-identical meshes on every run.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <vector>

namespace lsgrain {

struct BallastOptions {
    int count = 12;                      ///< particles
    unsigned seed = 1;                   ///< RNG seed
    double dMin = 0.0224, dMax = 0.063;  ///< volume-equivalent diameter range, m (grading 22.4-63 mm)
    int planes = 14;                     ///< cutting planes per particle
    int subdivisions = 2;                ///< midpoint subdivisions (each multiplies triangles by 4)
    double roughness = 0.015;            ///< surface perturbation amplitude, fraction of D_eq
};

struct BallastParticle {
    Mesh mesh;        ///< m, closed, outward wound, volume centroid at the origin
    double deq = 0;   ///< volume-equivalent diameter, m
};

std::vector<BallastParticle> generateBallast(const BallastOptions& options);

/// Inverse CDF of a representative ballast grading by mass (fraction of mass passing sieve d):
///   d (mm)    22.4  31.5  40    50    63
///   passing   0     0.10  0.40  0.75  1.00
/// piecewise linear in log(d). For another range the knots are mapped linearly in log(d) from
/// [22.4, 63] mm onto [dMin, dMax] (same shape of curve). u in [0,1) (clamped), d in m:
/// d(0) = dMin exactly, d(u -> 1) -> dMax. generateBallast draws each D_eq from this curve, so
/// the set's diameters follow the grading counted by particle (a set matching it by mass would
/// hold more small particles).
double sampleGradingDiameter(double u, double dMin, double dMax);

}  // namespace lsgrain
