// Triaxial checkpoint file: a header with a format mark, the payload's size and its
// 64-bit FNV-1a checksum, checked before anything is used; and, first in the payload, the config
// values a resume must keep (canonical text, with its hash), so that `--resume` with a changed
// friction or stiffness is refused instead of continuing as if unchanged. Layout:
//   u64 magic "lsgtri04" | u64 payload bytes | u64 FNV-1a of the payload |
//   payload: u64 n | n bytes of config text | u64 FNV-1a of the text | run state, output ledger,
//   simulation (triaxial_run_state.cpp). Older formats are refused with a line saying so.
// Keys free to change on resume (kResumeFreeKeys): output.every, output.vtk_every,
// output.checkpoint_every, output.contacts_every, shear.axial_strain, isotropic.max_steps.
#pragma once
#include "lsgrain/triaxial/triaxial_config.h"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace lsgrain {

/// 64-bit FNV-1a of n bytes, continuing from h.
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ull);

/// "section.key = value" lines, one per config value that must not change on resume, in a fixed
/// order, numbers with 17 significant digits: comments, whitespace, key order and keys written out at
/// their defaults do not change it. shapes.files are the resolved paths.
std::string resumeConfigText(const TriaxialConfig& c);

/// Writes `path` atomically: header, then the config block of `config`, then what `payload` writes.
/// Throws lsgrain::Error naming the path when it cannot be written.
void writeTriaxialCheckpoint(const std::string& path, const TriaxialConfig& config, const std::function<void(std::ostream&)>& payload);

/// Opens `path` and checks, before anything is used: the format mark ("not a triaxial checkpoint of
/// this version"), the size and checksum ("corrupt"), and that `config` agrees with the run's on every
/// key outside kResumeFreeKeys (an error naming the config file, the checkpoint and the keys).
/// Returns a stream at the run state, after the config block.
std::unique_ptr<std::istream> openTriaxialCheckpoint(const std::string& path, const TriaxialConfig& config);

/// Writes `text` as the whole of `path` (atomically, io/text_file.h); throws lsgrain::Error
/// "PATH: cannot write..." (a full disk included).
void writeText(const std::string& path, const std::string& text);

}  // namespace lsgrain
