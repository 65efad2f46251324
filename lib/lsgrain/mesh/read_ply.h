// readPly: our own PLY reader (assimp 5.2's PLY header parser swallows whitespace bytes after
// `end_header`, so it misreads valid binary files whose first data byte is 0x20, 0x0a, 0x09, ...).
// Input: path of an ascii, binary_little_endian or binary_big_endian PLY; `scale` multiplies every
// coordinate (file units -> m).
// Output: Mesh with the `vertex` element's x,y,z (any numeric type; other properties skipped) and
// the `face` element's `vertex_indices` / `vertex_index` lists, polygons fan-triangulated, faces of
// fewer than three vertices dropped; other elements skipped. No repair (see clean_mesh.h):
// non-finite coordinates are returned as read.
// Throws lsgrain::Error "<path>: <problem>" (one line) for a bad header, a truncated file, a count
// the remaining bytes cannot hold (refused before allocating), a bad number or an index out of range.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>

namespace lsgrain {

Mesh readPly(const std::string& path, double scale = 1.0);

}  // namespace lsgrain
