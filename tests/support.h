// Test support: analytic meshes and an independent exact polyhedral computation (divergence
// theorem over tetrahedra; alpha_p by quadrature over sub-triangles). Written apart from lib/ on
// purpose: tests compare the library's level-set results against these.
#pragma once
#include "lsgrain/mesh/load_mesh.h"

#include <Eigen/Dense>
#include <string>

namespace test {

/// Unit icosphere subdivided `levels` times (20 * 4^levels triangles), outward wound.
lsgrain::Mesh icosphere(int levels);
/// Axis-aligned box [-a,a]x[-b,b]x[-c,c], each face split into n x n squares (2 triangles each).
lsgrain::Mesh box(double a, double b, double c, int n);
/// Scale vertex coordinates per axis.
lsgrain::Mesh scaled(lsgrain::Mesh m, const Eigen::Vector3d& s);
/// Wrap a mesh as LoadedMesh (report.volume filled), as loadMesh would return it.
lsgrain::LoadedMesh asLoaded(const lsgrain::Mesh& m, const std::string& name = "test");

struct Polyhedral {
    double volume = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // unit density, about the centroid
    Eigen::Vector3d moments;                             // ascending
    double flakiness = 0, elongation = 0;                // from the inertia-equivalent ellipsoid
    double alphaPDeg = 0;                                // area-weighted mean angle, Eq. 1
    double area = 0;
};
/// Exact mass properties of a closed outward mesh; alpha_p by k x k sub-triangle quadrature.
Polyhedral polyhedral(const lsgrain::Mesh& m, int quadrature = 4);

/// Random rotation (deterministic from seed).
Eigen::Matrix3d rotation(unsigned seed);

/// An empty scratch folder in the temp directory, "lsgrain-test-NAME" (removed and made anew).
std::string scratchDir(const std::string& name);
/// A whole file as bytes ("" when unreadable).
std::string readFile(const std::string& path);

/// Path of a shared scan folder, or "" (with a printed note) when ../shared is absent.
std::string sharedScans();

}  // namespace test
