// TriaxialEngine: another engine that steps a triaxial run's bodies, e.g.
// LIGGGHTS over MPI (lib/lsgrain/liggghts/liggghts_engine.h). TriaxialRun keeps one copy of the
// protocol, the recorder, the outputs and the checkpoint; the engine steps the bodies and the six
// walls of the box (servo on sigma_0 with the box's face areas, as TriaxialRun does per step) and
// copies its state into TriaxialRun's Simulation, which then only mirrors it for the recorder.
// Units: SI.
#pragma once
#include "lsgrain/dem/servo_wall.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/triaxial_stage.h"

#include <string>

namespace lsgrain {

/// How the six walls move in the coming steps.
struct TriaxialWallControl {
    /// Compression: all six on the servo; Shear: the four lateral on it, bottom fixed, top at topSpeed.
    TriaxialStage stage = TriaxialStage::Compression;
    ServoWall servo;          ///< target sigma_0 (Pa), alpha, maximum speed
    double topSpeed = 0;      ///< m/s, along the top wall's normal (stage 1)
    double friction = 0;      ///< mu between bodies
    double wallFriction = 0;  ///< mu against the walls
};

class TriaxialEngine {
public:
    virtual ~TriaxialEngine() = default;
    /// Takes the placed specimen from `sim` (bodies, the six walls, dt, law and options as built
    /// by TriaxialRun); `dir` is the run folder (the engine may keep files there).
    virtual void start(const Simulation& sim, const std::string& dir) = 0;
    /// Continues from the engine's checkpoint in `dir` (written by save at the same step as
    /// checkpoint.bin, whose state `sim` now holds).
    virtual void resume(const Simulation& sim, const std::string& dir) = 0;
    virtual void control(const TriaxialWallControl& c) = 0;
    /// Advances n steps.
    virtual void run(long n) = 0;
    /// Copies the engine's state into sim (Simulation::adoptState); with contacts, the touching
    /// contacts too (else sim keeps none).
    virtual void copyState(Simulation& sim, bool contacts) = 0;
    /// Writes the engine's checkpoint for the current step into `dir`, before checkpoint.bin is
    /// written; it keeps the previous one (a kill between the two leaves checkpoint.bin on it).
    virtual void save(const std::string& dir) = 0;
};

}  // namespace lsgrain
