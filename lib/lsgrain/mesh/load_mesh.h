// loadMesh: read a particle surface (STL binary/ASCII, OBJ, PLY, OFF, anything assimp reads),
// scale it to metres and repair it into a closed solid (see clean_mesh.h).
// Input: path, units of the file's coordinates. Output: LoadedMesh (mesh in m, report).
// Throws lsgrain::Error "<path>: <problem>" for unreadable, empty, open or degenerate files and for
// absurd sizes (equivalent diameter outside 1 um .. 1 km); warns when the size suggests the other
// unit (D_eq outside 1 mm .. 2 m).
#pragma once
#include "lsgrain/mesh/clean_mesh.h"
#include "lsgrain/mesh/units.h"

#include <string>

namespace lsgrain {

/// Equivalent diameters a particle may have, m (1 um .. 1 km): outside, a size is an error.
constexpr double kMinParticleDiameter = 1e-6;
constexpr double kMaxParticleDiameter = 1e3;

struct MeshLoadOptions {
    LengthUnit units = LengthUnit::m;
    CleanOptions clean;
};

struct LoadedMesh {
    std::string source;  ///< path as given
    LengthUnit units = LengthUnit::m;
    Mesh mesh;           ///< metres, closed, outward wound
    MeshReport report;
};

/// Raw triangles of a file as stored (node transforms applied), scaled by `scale`; no repair.
Mesh readMeshFile(const std::string& path, double scale = 1.0);

LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {},
                    const WarningSink& warnings = {});

/// Volume-equivalent sphere diameter D_eq = (6V/pi)^(1/3), m.
double equivalentDiameter(double volume);

}  // namespace lsgrain
