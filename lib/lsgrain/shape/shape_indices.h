// shapeIndices: form and angularity indices of section 2.1 from mass properties and surface measures.
// - D_eq = (6V/pi)^(1/3) (m).
// - Inertia-equivalent ellipsoid: same mass and principal moments I1 <= I2 <= I3,
//   semi-axes a_i^2 = 5 (I_j + I_k - I_i) / (2m); L >= I >= S are the full axis lengths (m).
// - Flakiness F = S/I, elongation E = I/L (Zingg class with the 2/3 limits).
// - alpha_p (degrees, Eq. 1), surface area (m^2), Wadell sphericity pi^(1/3) (6V)^(2/3) / A.
#pragma once
#include "lsgrain/levelset/mass_properties.h"
#include "lsgrain/shape/surface_measures.h"

#include <string>

namespace lsgrain {

struct ShapeIndices {
    double deq = 0.0;                 ///< m
    double L = 0.0, I = 0.0, S = 0.0; ///< ellipsoid full axis lengths, m (L >= I >= S)
    double flakiness = 0.0;           ///< F = S/I
    double elongation = 0.0;          ///< E = I/L
    std::string zingg;                ///< equant | oblate | prolate | bladed
    double alphaPDeg = 0.0;           ///< degrees
    double area = 0.0;                ///< m^2
    double sphericity = 0.0;          ///< Wadell
};

ShapeIndices shapeIndices(const MassProperties& mass, const SurfaceMeasures& surface);

/// Zingg (1935) class from F = S/I and E = I/L with the 2/3 limits.
std::string zinggClass(double flakiness, double elongation);

}  // namespace lsgrain
