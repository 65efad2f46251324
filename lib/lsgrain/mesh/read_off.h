// readOff: our own reader of ASCII OFF (Geomview: `OFF`, with optional C/N/ST/4 prefixes, `#`
// comments, counts `nv nf ne`, vertices `x y z [more]`, faces `n i1 .. in [colour]`). assimp 5.2's
// OFF reader trusts the header's counts and indices (fuzzing: multi-GB allocations and reads past
// its vertex array), so OFF files come here.
// The keyword may be missing (the file then starts with the counts).
// Input: path; `scale` multiplies every coordinate (file units -> m).
// Output: Mesh, polygons fan-triangulated, faces of fewer than three vertices dropped; no repair.
// Throws lsgrain::Error "<path>: <problem>" (one line) for a bad header, binary OFF, counts the file
// cannot hold (refused before allocating), a bad number, a truncated file or an index out of range.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>

namespace lsgrain {

Mesh readOff(const std::string& path, double scale = 1.0);

/// True when the file is named .off (any case) or its first word is an OFF keyword (OFF, COFF, NOFF, STOFF, 4OFF, ...).
bool looksLikeOff(const std::string& path);

}  // namespace lsgrain
