// Shared by the libFuzzer targets (tests/fuzz): a scratch folder per process for the input file,
// and the small simulation whose checkpoints fuzz_checkpoint reads (the seed generator writes one).
#pragma once
#include "lsgrain/dem/simulation.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace fuzz {

/// Writes the input to `name` in this process's scratch folder (made once, removed at exit).
std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/// Two spheres (radius 10 mm, two shapes) resting on a wall, pressed together: the same
/// shapes, law and options every call, so that a checkpoint of one loads into another.
std::unique_ptr<lsgrain::Simulation> checkpointSimulation(bool withBodies);

}  // namespace fuzz
