// checkVdbFile: walks a .vdb file's structure before OpenVDB reads it, and refuses what would make
// OpenVDB 10.0's reader overflow a buffer, allocate sizes read from the file, loop on counts past
// the end of the file or load a bool from a raw byte (found by tests/fuzz/fuzz_vdb; upstream fixed
// the chunk overflow in OpenVDB 11, commit f02e7e1, after Debian 12's 10.0.1).
//
// Input: a path. Output: the file's grid descriptors, in file order. Every float grid (the only
// grids readLevelSets hands to OpenVDB) is walked to its last byte: metadata, transform, the
// tree's topology and every compressed chunk; each count, length and offset must fit the file.
// Other grids are listed, not walked (readLevelSets never reads them). Supported: file format
// 222-224 (OpenVDB 3.0 and later, Blender and Houdini included) with grid offsets, linear
// transforms. Throws lsgrain::Error "PATH: not a VDB file" or
// "PATH: corrupt or truncated VDB file: [grid 'NAME': ]WHAT (byte N)".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace lsgrain {

struct VdbGridEntry {
    std::string name;  // as OpenVDB's File::readGrid takes it ("name", or "name[1]" for a repeat)
    std::string type;  // grid type without the half-float suffix, e.g. "Tree_float_5_4_3"
    bool halfFloat = false;
    bool isFloat = false;  // the type of openvdb::FloatGrid
};

std::vector<VdbGridEntry> checkVdbFile(const std::string& path);

}  // namespace lsgrain
