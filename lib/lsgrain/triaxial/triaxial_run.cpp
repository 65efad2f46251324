#include "lsgrain/triaxial/triaxial_run.h"

#include "lsgrain/critical_state.h"
#include "lsgrain/dem/core_solid_fraction.h"
#include "lsgrain/dem/love_weber.h"
#include "lsgrain/dem/servo_wall.h"
#include "lsgrain/dem/vtk_snapshots.h"
#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"
#include "lsgrain/micro/micro_measures.h"
#include "lsgrain/triaxial/checkpoint_guard.h"
#include "lsgrain/triaxial/shape_library.h"
#include "lsgrain/triaxial/triaxial_specimen.h"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsgrain {
namespace {

/// Run state beside the simulation's (plain data, saved in the checkpoint).
struct RunState {
    int stage = 0;
    double H0 = 0, V0 = 0, e0 = 0, phiPeak = 0, critPhi = 0, critE = 0, critQP = 0, maxInertial = 0, maxInertialCurrent = 0, coreSolid = 0, critECore = 0;
    long critN = 0, critNCore = 0, shearStart = 0;
    double endCompression[9] = {};  // walls xx yy zz, Love-Weber (Eq. 7) xx yy zz, with walls xx yy zz (Pa)
};

std::string fsMessage(const std::filesystem::filesystem_error& e, const std::string& dir)
{
    return (e.path1().empty() ? dir : e.path1().string()) + ": " + e.code().message();
}

const char* kHeader =
    "time_s,step,stage,eps1,eps_v,void_ratio,p_Pa,q_Pa,q_over_p,phi_mob_deg,coordination,sxx_wall_Pa,syy_wall_Pa,szz_wall_Pa,"
    "kinetic_J,inertial_number,p_bodies_Pa,q_bodies_Pa,void_ratio_core,inertial_number_current,box_x_m,box_y_m,box_z_m,"
    "mean_overlap_m\n";

}  // namespace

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
    WarningSink warn;
    TriaxialSetup setup;
    std::string stage;  // what the set-up is doing, for an out-of-memory message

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

    void writeRow()
    {
        const Eigen::Vector3d L = box();
        // Eq. 7 with the wall contacts' branches (centroid -> contact point): the body contacts
        // alone miss the load carried by the layer at the walls (docs/triaxial.md), a bias that
        // grows as the box flattens in shear. Both are written.
        const Eigen::Matrix3d s = loveWeber(true), sb = loveWeber(false);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (s + s.transpose()));
        const Eigen::Vector3d ev = es.eigenvalues();  // ascending: sigma3, sigma2, sigma1
        const double p = ev.sum() / 3, q = ev[2] - ev[0];
        const Eigen::Vector3d evb = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (sb + sb.transpose()), Eigen::EigenvaluesOnly).eigenvalues();
        const double pb = evb.sum() / 3, qb = evb[2] - evb[0];
        const double phi = ev[2] + ev[0] > 0 ? std::asin(std::min(1.0, q / (ev[2] + ev[0]))) * 180 / M_PI : 0;  // loose states: sigma3 < 0
        const double eps1 = st.H0 > 0 ? (st.H0 - L.z()) / st.H0 : 0, epsV = st.V0 > 0 ? std::log(st.V0 / L.prod()) : 0;
        const double e = L.prod() / solidVolume - 1, core = coreSolid(), eCore = core > 0 ? 1 / core - 1 : std::nan("");  // nan: no core
        int pp = 0;
        double overlap = 0;  // mean deepest-node overlap of the body contacts (rigidity: < 1e-3 D50)
        for (const auto& r : sim->contacts())
            if (r.b >= 0) ++pp, overlap += r.overlap;
        overlap = pp > 0 ? overlap / pp : 0;
        // I from the configured rate (relative to H0), and from the rate relative to the current
        // height, eps1_dot H0 / H (docs/triaxial.md "Rate and density scaling").
        const double I = st.stage == 1 ? inertialNumber(p) : 0, Icur = st.stage == 1 && L.z() > 0 ? I * st.H0 / L.z() : 0;
        if (st.stage == 1) {
            st.phiPeak = std::max(st.phiPeak, phi);
            st.maxInertial = std::max(st.maxInertial, I);
            if (Icur > 1e-3 && st.maxInertialCurrent <= 1e-3 && warn)  // the first row above 1e-3
                warn("inertial number " + num(Icur) + " with the strain rate relative to the current height, at eps1 " + num(eps1) +
                     ": above 1e-3 (a lower strain_rate keeps the end quasi-static too)");
            st.maxInertialCurrent = std::max(st.maxInertialCurrent, Icur);
            if (eps1 >= kCriticalStateStrain) {
                st.critPhi += phi, st.critE += e, st.critQP += p > 0 ? q / p : 0, ++st.critN;
                if (core > 0) st.critECore += eCore, ++st.critNCore;
            }
        }
        char line[640];
        std::snprintf(line, sizeof line, "%.9g,%ld,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4g,%.6g,%.6g,%.6g,%.4g,%.3g,%.6g,%.6g,%.6g,%.3g,%.6g,%.6g,%.6g,%.4g\n",
                      sim->time(), sim->steps(), st.stage, eps1, epsV, e, p, q, p > 0 ? q / p : 0, phi, 2.0 * pp / double(sim->bodies().size()),
                      sim->walls()[1].stress(), sim->walls()[3].stress(), sim->walls()[5].stress(), sim->kineticEnergy(), I, pb, qb, eCore,
                      Icur, L.x(), L.y(), L.z(), overlap);
        append("timeseries.csv", line);
        const ContactSnapshot snap = contactSnapshot(*sim, L, st.stage, eps1);
        append("micro.csv", microCsvRow(snap, microMeasures(snap)));
        status.axialStrain = eps1, status.meanStress = p;
    }

    void append(const std::string& name, const std::string& text) const
    {
        std::ofstream f(dir + "/" + name, std::ios::app);
        f << text;
        f.flush();
        if (!f) throw Error(dir + "/" + name + ": cannot append");
    }

    double axialStrain() const { return st.stage >= 1 && st.H0 > 0 ? (st.H0 - box().z()) / st.H0 : 0; }

    /// VTK files and the contact records (contacts/contacts_STEP.bin and .csv, micro/contact_snapshot.h).
    void snapshot(bool withVtk = true)
    {
        if (withVtk) vtk->write(*sim);
        const ContactSnapshot snap = contactSnapshot(*sim, box(), st.stage, axialStrain());
        char name[64];
        std::snprintf(name, sizeof name, "/contacts/contacts_%010ld", sim->steps());
        writeContactSnapshot(snap, dir + name + ".bin");
        writeContactSnapshotCsv(snap, dir + name + ".csv");
    }

    TriaxialResult result() const
    {
        TriaxialResult r;
        r.particles = sim->bodies().size(), r.shapes = shapes.size(), r.d50 = d50, r.dt = sim->dt();
        r.densityScaling = c.densityScaling, r.stage = st.stage, r.steps = sim->steps(), r.time = sim->time();
        if (st.stage >= 1) {
            r.e0 = st.e0, r.coreSolidFraction = st.coreSolid;
            for (int k = 0; k < 9; ++k) r.endCompression[std::size_t(k)] = st.endCompression[k];
            r.phiPeakDeg = st.phiPeak, r.maxInertialNumber = st.maxInertial, r.maxInertialNumberCurrentHeight = st.maxInertialCurrent;
        }
        if (st.critN > 0) {
            const double n = double(st.critN);
            r.criticalRows = st.critN, r.phiCDeg = st.critPhi / n, r.eC = st.critE / n, r.qOverPC = st.critQP / n;
            if (st.critNCore == st.critN) r.eCCore = st.critECore / n;
        }
        return r;
    }

    void writeSummary() const
    {
        AtomicFile out(dir + "/summary.json");
        writeText(out.tempPath(), triaxialSummaryJson(result()));
        out.commit();
    }

    void checkpoint() const
    {
        writeTriaxialCheckpoint(dir + "/checkpoint.bin", c, [this](std::ostream& f) {
            f.write(reinterpret_cast<const char*>(&st), sizeof st);
            const auto& t = vtk->times();
            const std::uint64_t n = t.size();
            f.write(reinterpret_cast<const char*>(&n), sizeof n);
            f.write(reinterpret_cast<const char*>(t.data()), std::streamsize(n * sizeof(double)));
            sim->save(f);
        });
    }

    /// The run state from a checked checkpoint stream (checkpoint_guard.h); returns the snapshot times.
    std::vector<double> restore(std::istream& f)
    {
        const std::string path = dir + "/checkpoint.bin";
        std::uint64_t n = 0;
        f.read(reinterpret_cast<char*>(&st), sizeof st);
        f.read(reinterpret_cast<char*>(&n), sizeof n);
        if (!f || n > (1u << 30)) throw Error(path + ": truncated");
        std::vector<double> times(n);
        f.read(reinterpret_cast<char*>(times.data()), std::streamsize(n * sizeof(double)));
        try {
            sim->load(f);
        } catch (const Error& e) {
            throw Error(path + ": " + e.what());
        }
        return times;
    }

    /// The loose specimen and the first forces (the time step's stability, initial overlaps), after
    /// the memory check; errors name the config (no file exists yet).
    void placeSpecimen(const std::vector<int>& which, double L)
    {
        const std::string cfg = c.path.empty() ? "triaxial" : c.path;
        const TriaxialEstimate est = estimateTriaxialRun(c, shapes, which, setup.availableMemoryBytes > 0 ? setup.availableMemoryBytes : availableMemoryBytes());
        checkMemory(est, c);
        if (setup.estimate) setup.estimate(est);
        stage = "placing " + std::to_string(which.size()) + " bodies";
        placeTriaxialSpecimen(*sim, c, shapes, which, L, setup.placing);
        setAreas();
        stage = "computing the first forces of " + std::to_string(which.size()) + " bodies";
        try {
            sim->computeForces();
        } catch (const Error& e) {
            const bool dt = std::string(e.what()).find("stability limit") != std::string::npos;
            throw Error(cfg + ": " + e.what() + (dt ? " (lower integration.time_step_factor, now " + num(c.timeStepFactor) + ")" : ""));
        }
    }

    void build(bool resume)
    {
        // Every check that can fail comes before the first file (issue 19): folder, checkpoint,
        // shapes, memory, the time step's stability and initial overlaps (computeForces).
        checkRunFolder(dir);
        const std::string cpPath = dir + "/checkpoint.bin";
        if (resume && !std::filesystem::exists(cpPath)) throw Error(cpPath + ": no checkpoint to resume from");
        std::unique_ptr<std::istream> cp;
        if (resume) cp = openTriaxialCheckpoint(cpPath, c);  // checksum and config, before use
        stage = "loading the shape library (" + std::to_string(c.files.size()) + " files)";
        ShapeLibraryOptions so;
        so.grid = c.grid, so.scale = c.scale, so.density = c.density * c.densityScaling, so.nodes = c.nodes, so.resolution = c.resolution;
        so.units = parseLengthUnit(c.units);
        density = so.density;
        shapes = loadShapeLibrary(c.files, so);
        std::vector<int> which;
        const int n = c.count > 0 ? c.count : c.copies * int(shapes.size());
        stage = "listing " + std::to_string(n) + " bodies";
        for (int i = 0; i < n; ++i) which.push_back(i % int(shapes.size()));
        for (int s : which) solidVolume += shapes[std::size_t(s)]->volume();
        d50 = medianDiameter(shapes, which);
        SimulationOptions o;
        o.timeStepFactor = c.timeStepFactor;
        o.localDamping = c.localDamping;
        sim = std::make_unique<Simulation>(shapes, std::make_shared<LinearContactLaw>(c.law), o);
        servo.target = c.confining, servo.alpha = c.servoAlpha, servo.maxSpeed = c.servoMaxSpeed;
        servo.validate();
        const double L = std::cbrt(solidVolume / c.solidFraction);
        std::vector<double> times;
        if (resume) {  // bodies and walls come from the checkpoint
            stage = "reading " + cpPath;
            times = restore(*cp);
            cp.reset();
        } else {
            placeSpecimen(which, L);
        }
        stage = "writing the run folder";
        const bool created = !std::filesystem::exists(dir);
        try {
            std::error_code ec;
            std::filesystem::create_directories(dir + "/contacts", ec);
            if (ec) throw Error(dir + "/contacts: cannot create: " + ec.message());
            vtk = std::make_unique<VtkSnapshots>(dir + "/vtk", shapes);
            if (resume) {
                vtk->restore(std::move(times));
                trimRunAfterCheckpoint(dir, sim->steps());
                return;
            }
            writeText(dir + "/timeseries.csv", kHeader);
            writeText(dir + "/micro.csv", microCsvHeader());
            snapshot();
            writeRow();
            writeSummary();
        } catch (...) {  // a half-made run folder would be taken for a run: remove what we made
            std::error_code ec;
            if (created) std::filesystem::remove_all(dir, ec);
            throw;
        }
    }

    bool compressed() const
    {
        double ek = sim->kineticEnergy() / double(sim->bodies().size());
        if (!(ek < c.kineticRatio * c.law.kn * d50 * d50)) return false;
        for (int k = 0; k < 6; ++k)
            if (std::abs(sim->walls()[std::size_t(k)].stress() / c.confining - 1) > c.stressTolerance) return false;
        return true;
    }

    void startShear()
    {
        const Eigen::Vector3d L = box();
        const Eigen::Matrix3d lw = loveWeber(false), lww = loveWeber(true);
        for (int a = 0; a < 3; ++a) {
            st.endCompression[a] = sim->walls()[std::size_t(2 * a + 1)].stress();
            st.endCompression[3 + a] = lw(a, a), st.endCompression[6 + a] = lww(a, a);
        }
        st.e0 = L.prod() / solidVolume - 1;
        st.coreSolid = coreSolid();
        st.H0 = L.z(), st.V0 = L.prod(), st.stage = 1, st.shearStart = sim->steps();
        sim->setFriction(c.friction);
        for (int k = 0; k < 6; ++k) sim->wall(k).friction = c.wallFriction;
        snapshot();
        writeSummary();
        const double I = inertialNumber(c.confining);
        if (warn && I > 1e-3)
            warn("inertial number " + num(I) + " at the strain rate " + num(c.strainRate) + " 1/s is above 1e-3: not quasi-static");
    }
};

TriaxialRun::TriaxialRun(const TriaxialConfig& config, std::string dir, bool resume, const WarningSink& warn)
    : TriaxialRun(config, std::move(dir), resume, TriaxialSetup{warn, {}, {}, 0})
{
}

TriaxialRun::TriaxialRun(const TriaxialConfig& config, std::string dir, bool resume, const TriaxialSetup& setup) : m_(new Impl)
{
    m_->c = config, m_->dir = std::move(dir), m_->warn = setup.warn, m_->setup = setup;
    try {
        m_->build(resume);
    } catch (const std::filesystem::filesystem_error& e) {  // an Error naming the path, not "internal error" (issue 19)
        throw Error(fsMessage(e, m_->dir));
    } catch (const std::bad_alloc&) {
        throw Error(m_->dir + ": out of memory while " + m_->stage + " (fewer bodies, nodes or a coarser resolution)");
    }
    m_->status.stage = m_->st.stage, m_->status.steps = m_->sim->steps();
}

TriaxialRun::~TriaxialRun() = default;

const Simulation& TriaxialRun::simulation() const { return *m_->sim; }
const TriaxialStatus& TriaxialRun::status() const { return m_->status; }
TriaxialResult TriaxialRun::result() const { return m_->result(); }

bool TriaxialRun::run(const std::function<void(const TriaxialStatus&)>& progress, const std::function<bool()>& stop)
{
    try {
        return runSteps(progress, stop);
    } catch (const std::filesystem::filesystem_error& e) {
        throw Error(fsMessage(e, m_->dir));
    } catch (const std::bad_alloc&) {
        throw Error(m_->dir + ": out of memory at step " + std::to_string(m_->sim->steps()));
    }
}

bool TriaxialRun::runSteps(const std::function<void(const TriaxialStatus&)>& progress, const std::function<bool()>& stop)
{
    Impl& m = *m_;
    const auto t0 = std::chrono::steady_clock::now();
    const long s0 = m.sim->steps();
    while (m.st.stage < 2) {
        if (stop && stop()) {
            m.checkpoint();
            return false;
        }
        Simulation& sim = *m.sim;
        const double dt = sim.dt();  // set when the forces were first computed
        if (m.st.stage == 0) {
            for (int k = 0; k < 6; ++k) m.servo.control(sim.wall(k), dt);
        } else {
            for (int k = 0; k < 4; ++k) m.servo.control(sim.wall(k), dt);
            sim.wall(4).velocity.setZero();
            sim.wall(5).velocity = m.c.strainRate * m.st.H0 * sim.walls()[5].normal;
        }
        sim.step();
        m.setAreas();
        const long n = sim.steps();
        if (n % m.c.outputEvery == 0) m.writeRow();
        const bool vtkNow = m.c.vtkEvery > 0 && n % m.c.vtkEvery == 0;
        if (vtkNow || (m.c.contactsEvery > 0 && n % m.c.contactsEvery == 0)) m.snapshot(vtkNow);
        if (m.st.stage == 0 && n % 100 == 0 && m.compressed()) {
            m.writeRow();
            m.startShear();
        } else if (m.st.stage == 0 && n >= m.c.maxCompressionSteps) {
            throw Error("isotropic compression did not settle in " + std::to_string(n) + " steps (isotropic.max_steps)");
        } else if (m.st.stage == 1 && (m.st.H0 - m.box().z()) / m.st.H0 >= m.c.axialStrain) {
            m.writeRow();
            m.snapshot();
            m.st.stage = 2;
        }
        if (n % m.c.checkpointEvery == 0 || m.st.stage == 2) m.checkpoint();
        m.status.stage = m.st.stage, m.status.steps = n;
        if (progress && n % 100 == 0) {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            m.status.stage = m.st.stage, m.status.steps = n, m.status.stepsPerSecond = wall > 0 ? double(n - s0) / wall : 0;
            const double eps1 = m.st.stage == 1 ? (m.st.H0 - m.box().z()) / m.st.H0 : 0;
            m.status.axialStrain = eps1;
            m.status.remainingSeconds = m.st.stage == 1 && m.status.stepsPerSecond > 0
                                            ? (m.c.axialStrain - eps1) / (m.c.strainRate * dt) / m.status.stepsPerSecond
                                            : -1;
            progress(m.status);
        }
    }
    m.status.stage = 2;
    m.writeSummary();
    return true;
}

}  // namespace lsgrain
