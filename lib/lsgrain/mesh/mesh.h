// Mesh: an indexed triangle mesh in metres, triangles wound counter-clockwise seen from outside
// (outward normals), so that the divergence-theorem signed volume is positive.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

namespace lsgrain {

struct Mesh {
    std::vector<Eigen::Vector3d> vertices;      ///< positions, m
    std::vector<std::array<int, 3>> triangles;  ///< vertex indices, outward winding

    bool empty() const { return triangles.empty(); }
};

/// Signed volume (m^3) enclosed by the triangles, by the divergence theorem: sum of
/// det(v0, v1, v2)/6. Positive for a closed mesh with outward winding.
double signedVolume(const Mesh& mesh);

/// Axis-aligned bounding box of the vertices (min, max), m.
std::pair<Eigen::Vector3d, Eigen::Vector3d> boundingBox(const Mesh& mesh);

/// Apply x -> R x + t to every vertex (R a rotation: winding is kept).
void transform(Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// Reverse the winding of every triangle.
void flipWinding(Mesh& mesh);

}  // namespace lsgrain
