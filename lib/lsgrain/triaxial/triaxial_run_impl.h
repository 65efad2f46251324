// TriaxialRun's internals (internal header, not installed): the run state saved in checkpoints
// and the Impl every piece of the run shares. The protocol (specimen, compression, shear) is in
// triaxial_run.cpp, the recorder (timeseries.csv, micro.csv, snapshots, summary.json) in
// triaxial_recorder.cpp, and the checkpoint of the run state in triaxial_run_state.cpp.
#pragma once
#include "lsgrain/dem/core_solid_fraction.h"
#include "lsgrain/dem/love_weber.h"
#include "lsgrain/dem/servo_wall.h"
#include "lsgrain/dem/vtk_snapshots.h"
#include "lsgrain/triaxial/output_ledger.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace lsgrain {

/// Run state beside the simulation's (saved in the checkpoint field by field).
struct RunState {
    int stage = 0;
    double H0 = 0, V0 = 0, e0 = 0, phiPeak = 0, critPhi = 0, critE = 0, critQP = 0, maxInertial = 0, maxInertialCurrent = 0, coreSolid = 0, critECore = 0;
    long critN = 0, critNCore = 0, shearStart = 0;
    double endCompression[9] = {};  // walls xx yy zz, Love-Weber (Eq. 7) xx yy zz, with walls xx yy zz (Pa)
};

/// The timeseries.csv header (triaxial_recorder.cpp).
extern const char* const kTimeseriesHeader;

struct TriaxialRun::Impl {
    TriaxialConfig c;
    std::string dir;
    std::vector<std::shared_ptr<const Shape>> shapes;
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<VtkSnapshots> vtk;
    ServoWall servo;
    RunState st;
    TriaxialStatus status;
    double solidVolume = 0, d50 = 0, density = 0;
    Callbacks cb;  // the set-up's, then the running run()'s
    TriaxialSetup setup;
    std::string stage;  // what the set-up is doing, for an out-of-memory message
    std::string configJson;  // the effective config (effective_config.h), for summary.json
    OutputLedger ledger;     // what the run has written, for its checkpoints

    const Shape& shape(int i) const { return *shapes[std::size_t(i)]; }
    Eigen::Vector3d box() const
    {
        const auto& w = sim->walls();
        return {w[1].point.x() - w[0].point.x(), w[3].point.y() - w[2].point.y(), w[5].point.z() - w[4].point.z()};
    }
    Eigen::Matrix3d loveWeber(bool walls) const
    {
        const Eigen::Vector3d L = box();
        return loveWeberStress(sim->contacts(), sim->bodies(), L.prod(), walls);
    }
    void setAreas()
    {
        const Eigen::Vector3d L = box();
        for (int k = 0; k < 6; ++k) sim->wall(k).area = L[(k / 2 + 1) % 3] * L[(k / 2 + 2) % 3];
    }
    /// Solid fraction more than D50 inside every wall (dem/core_solid_fraction.h).
    double coreSolid() const
    {
        const auto& w = sim->walls();
        return coreSolidFraction(*sim, Eigen::Vector3d(w[0].point.x(), w[2].point.y(), w[4].point.z()), box(), d50);
    }
    double inertialNumber(double p) const { return p > 0 ? c.strainRate * d50 * std::sqrt(density / p) : 0; }

    void writeRow();                                   // triaxial_recorder.cpp
    void append(const std::string& name, const std::string& text);
    /// VTK files (bodies, contacts, walls) and the contact records (contacts/contacts_STEP.bin and .csv), at one time.
    void snapshot();
    TriaxialResult result() const;
    void writeSummary() const;
    void checkpoint();                                 // triaxial_run_state.cpp
    /// The run state from a checked checkpoint stream (checkpoint_guard.h); returns the snapshot times.
    std::vector<double> restore(std::istream& f);
    /// The loose specimen and the first forces (the time step's stability, initial overlaps), after
    /// the memory check; errors name the config (no file exists yet).
    void placeSpecimen(const std::vector<int>& which, double L);  // triaxial_run.cpp: the protocol
    void build(bool resume);
    bool compressed() const;
    void startShear();
    TriaxialWallControl wallControl() const;  // for an engine (triaxial_engine.h)
    void stopIfAsked();                         // a stop: checkpoint, then Interrupted
    void reportProgress(std::chrono::steady_clock::time_point t0, long steps0);
    double axialStrain() const { return st.stage >= 1 && st.H0 > 0 ? (st.H0 - box().z()) / st.H0 : 0; }
};

}  // namespace lsgrain
