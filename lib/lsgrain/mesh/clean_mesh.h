// cleanMesh: turn a triangle soup into a closed, consistently outward-wound solid.
// Input: a Mesh straight from a file (metres), the file's name for messages.
// Output: the repaired Mesh and a MeshReport; throws lsgrain::Error when the mesh cannot be a solid.
// Steps: weld bit-identical vertices; drop triangles that repeat a vertex (zero area); count
// boundary and non-manifold edges; refuse open meshes; split into edge-connected shells and make
// each consistently wound; flip the whole mesh when the largest shell has negative signed volume
// (inside-out); keep shells inside the main body as voids (wound inward, so the material volume is
// the signed volume); drop stray shells outside the main body smaller than `strayShellFraction` of
// its volume; refuse larger ones (one particle per file).
#pragma once
#include "lsgrain/error.h"
#include "lsgrain/mesh/mesh.h"

#include <cstddef>
#include <string>

namespace lsgrain {

struct MeshReport {
    std::size_t inputVertices = 0;
    std::size_t inputTriangles = 0;
    std::size_t weldedVertices = 0;       ///< vertices after welding and compaction
    std::size_t degenerateDropped = 0;    ///< triangles with a repeated vertex (zero area)
    std::size_t zeroAreaKept = 0;         ///< collinear triangles: kept, removing them would open the mesh
    std::size_t boundaryEdges = 0;        ///< edges used by one triangle (holes)
    std::size_t nonManifoldEdges = 0;     ///< edges used by more than two triangles
    std::size_t shells = 0;               ///< edge-connected shells kept (main body + voids)
    std::size_t voidShells = 0;           ///< shells inside the main body
    std::size_t strayShellsDropped = 0;   ///< small shells outside the main body, dropped
    std::size_t reorientedTriangles = 0;  ///< triangles flipped to agree with their shell
    bool insideOutFlipped = false;        ///< whole mesh had negative signed volume and was flipped
    double volume = 0.0;                  ///< material volume after repair, m^3
};

struct CleanOptions {
    /// Shells outside the main body with volume below this fraction of the main body's are
    /// dropped as scanning debris (with a warning); larger ones are an error.
    double strayShellFraction = 0.01;
};

/// Throws lsgrain::Error unless 0 <= strayShellFraction < 1 (at 1 an equal second body would be
/// dropped as debris).
void validate(const CleanOptions& options);

Mesh cleanMesh(const Mesh& soup, const std::string& name, const CleanOptions& options,
               MeshReport& report, const WarningSink& warnings = {});

/// Generalised winding number of the closed triangle set `tris` of `mesh` at point p
/// (1 inside an outward-wound closed surface, 0 outside).
double windingNumber(const Mesh& mesh, const std::vector<std::array<int, 3>>& tris,
                     const Eigen::Vector3d& p);

}  // namespace lsgrain
