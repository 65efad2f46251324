// LiggghtsEngine: a triaxial run's bodies stepped by LIGGGHTS over MPI,
// behind triaxial/triaxial_engine.h, so `lsgrain-liggghts triaxial CONFIG --out DIR` runs our
// protocol, recorder, outputs and checkpoints (TriaxialRun) with LIGGGHTS's domain decomposition,
// neighbour lists, ghost exchange, contact history and restart files.
// Rank 0 leads: TriaxialRun runs there and calls this engine; each call is broadcast and then done
// by every rank together. The other ranks call serve(), which does the leader's calls until it
// ends (the leader's destructor). Kept in the run folder's liggghts/: the shapes as .vdb files and
// shapes.txt (pair_style lsgrain's library, loaded once per rank), log.liggghts, and restart.bin
// (the checkpoint, written beside checkpoint.bin). One lsgrain thread per rank.
// A periodic Simulation runs in a `boundary p p p` box with fix lsgrain/cell (its cell, image
// counts and cell servo) in place of fix lsgrain/walls.
// Units: SI.
#pragma once
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/periodic_cell.h"
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_engine.h"

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lsgrain {

class FixLsgrainCell;
class FixLsgrainWalls;
class PairLsgrain;

/// What LIGGGHTS needs beyond the Simulation: TriaxialConfig's values.
struct LiggghtsEngineOptions {
    LinearLawParams law;
    double density = 0;        ///< kg/m^3, with the density scaling
    int nodes = 0;             ///< surface nodes per shape
    Damping damping;           ///< fix lsgrain/nve's, set on it as numbers (no text in between)
    bool bothDirections = true;
};

/// The options a triaxial config sets: its contact law, the density with its scaling (kg/m^3),
/// the local damping and the nodes per shape, as TriaxialRun gives them to our Simulation.
LiggghtsEngineOptions liggghtsEngineOptions(const TriaxialConfig& c);

class LiggghtsEngine : public TriaxialEngine {
public:
    /// The options matter on rank 0 only (it sends the styles to the others).
    LiggghtsEngine(MPI_Comm comm, const LiggghtsEngineOptions& options = {});
    ~LiggghtsEngine() override;
    void start(const Simulation& sim, const std::string& dir) override;
    void resume(const Simulation& sim, const std::string& dir) override;
    void control(const TriaxialWallControl& c) override;
    void run(long n) override;
    void copyState(Simulation& sim, bool contacts) override;
    void save(const std::string& dir) override;
    /// Ranks other than 0: do the leader's calls until it ends.
    void serve();
    bool leader() const { return rank_ == 0; }

private:
    static constexpr int kBodyWidth = 14;  // numbers per body sent and gathered: shape, x3, q (w x y z), v3, w3
    enum Op : int { kStart = 1, kResume, kControl, kRun, kCopy, kSave, kEnd };
    struct Message {
        int op = 0;
        std::vector<double> numbers;
        std::vector<std::string> strings;
    };
    void broadcast(Message& m) const;
    void execute(const Message& m);
    void open(const std::string& dir);
    void command(const std::string& line);
    void keepForces(bool on);
    std::string pairStyleCommand(const std::string& dir, double margin) const;
    void defineStyles(const std::string& pairStyle, double dt);
    void defineIntegrator(const Damping& damping);
    void defineCell();
    void doStart(const Message& m);
    void doResume(const Message& m);
    void doControl(const Message& m);
    void doCopy(bool contacts);
    void doSave(const std::string& dir);
    static std::string restartPath(const std::string& dir, long step);

    MPI_Comm comm_;
    int rank_ = 0, size_ = 1;
    LiggghtsEngineOptions o_;
    LAMMPS_NS::LAMMPS* lmp_ = nullptr;
    PairLsgrain* pair_ = nullptr;
    FixLsgrainWalls* walls_ = nullptr;  // walled runs
    FixLsgrainCell* cell_ = nullptr;     // periodic runs
    std::string dir_;
    bool ended_ = false;
    long steps0_ = 0;
    // The leader's copy of the gathered state (copyState)
    std::vector<Body> bodies_;
    std::vector<Wall> wallState_;
    std::vector<ContactRecord> records_;
    PeriodicCell cellState_;
    std::vector<Eigen::Vector3i> images_;
    Eigen::Vector3d modulus_ = Eigen::Vector3d::Zero();
    double elastic_ = 0, time_ = 0, dt_ = 0;
    long steps_ = 0;
};

/// Engines one after another over the same ranks (a study makes one per level). Rank 0 owns the
/// series and calls next() for each engine (which tells the other ranks); the others call
/// serve(), which serves each engine in turn until rank 0's series ends (its destructor).
class LiggghtsEngineSeries {
public:
    LiggghtsEngineSeries(MPI_Comm comm, const LiggghtsEngineOptions& options) : comm_(comm), o_(options) {}
    ~LiggghtsEngineSeries();
    std::shared_ptr<LiggghtsEngine> next();
    static void serve(MPI_Comm comm);

private:
    MPI_Comm comm_;
    LiggghtsEngineOptions o_;
};

}  // namespace lsgrain
