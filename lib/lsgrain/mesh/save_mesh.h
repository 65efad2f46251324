// saveMesh: write a Mesh (metres) as binary STL, OBJ or binary PLY through assimp, chosen by the
// file extension (.stl, .obj, .ply). Written atomically (temporary, checked, fsync, rename).
// `description` names what the file holds (e.g. "lsgrain ballast_000 A10.0, metres"): the binary
// STL header (79 characters at most) and the scene name of the other formats; default "lsgrain
// mesh, metres". Throws lsgrain::Error "<path>: <problem>" on an unknown extension or a write
// failure (a full disk included; a previous file stays).
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>

namespace lsgrain {

void saveMesh(const Mesh& mesh, const std::string& path, const std::string& description = "");

}  // namespace lsgrain
