// saveMesh: write a Mesh (metres) as binary STL, OBJ or binary PLY through assimp, chosen by the
// file extension (.stl, .obj, .ply). Written atomically (temporary file + rename).
// Throws lsgrain::Error "<path>: <problem>" on an unknown extension or a write failure.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>

namespace lsgrain {

void saveMesh(const Mesh& mesh, const std::string& path);

}  // namespace lsgrain
