// TriaxialRun's protocol: the specimen, isotropic compression and triaxial shear, and the public
// API (triaxial_run.h). The recorder is in triaxial_recorder.cpp, the run state's checkpoint in
// triaxial_run_state.cpp; triaxial_run_impl.h holds what they share.
#include "lsgrain/triaxial/triaxial_run.h"
#include "lsgrain/dem/box_walls.h"

#include "lsgrain/error.h"
#include "lsgrain/micro/micro_measures.h"
#include "lsgrain/io/atomic_file.h"
#include "lsgrain/triaxial/checkpoint_guard.h"
#include "lsgrain/triaxial/effective_config.h"
#include "lsgrain/dem/shape_library.h"
#include "lsgrain/triaxial/triaxial_run_impl.h"
#include "lsgrain/triaxial/triaxial_specimen.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>

namespace lsgrain {
namespace {

std::string fsMessage(const std::filesystem::filesystem_error& e, const std::string& dir)
{
    return (e.path1().empty() ? dir : e.path1().string()) + ": " + e.code().message();
}

// The run's progress: steps in compression, eps1 against the final strain in shear.
Progress progressOf(const TriaxialStatus& s, const TriaxialConfig& c)
{
    const bool compression = s.stage == TriaxialStage::Compression;
    Progress p{stageWord(s.stage), "", compression ? double(s.steps) : 100.0 * s.axialStrain, compression ? 0.0 : 100.0 * c.axialStrain,
               compression ? "steps" : "% axial strain", s.remainingSeconds, ""};
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s, step %ld, eps1 %.4f, p %.4g Pa, %.0f steps/s", compression ? "isotropic compression" : "triaxial shear",
                  s.steps, s.axialStrain, s.meanStress, s.stepsPerSecond);
    p.text = buf;
    if (s.remainingSeconds >= 0) p.text += ", " + std::to_string(long(s.remainingSeconds)) + " s left";
    return p;
}

/// A periodic cell must stay wider than its largest body reaches, D + skin (dem/periodic_broad_phase.h),
/// to the end of the shear: its height then, from a dense packing (solid fraction 0.70; the bundled
/// ballast compressed to 0.65 in a cell) and the final axial strain, is checked before anything runs.
/// Returns that height (m).
double checkPeriodicSize(const TriaxialConfig& c, const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& which,
                         double solidVolume)
{
    double rMax = 0, rMin = 1e300;
    for (int s : which) rMax = std::max(rMax, shapes[std::size_t(s)]->boundingRadius()), rMin = std::min(rMin, shapes[std::size_t(s)]->boundingRadius());
    const double need = 2 * rMax + 0.1 * rMin, height = std::cbrt(solidVolume / 0.70) * (1 - c.axialStrain);
    if (height < need)
        throw Error((c.path.empty() ? std::string("triaxial") : c.path) + ": " + (c.count > 0 ? "shapes.count" : "shapes.copies") + ": " + std::to_string(which.size()) +
                    " bodies make a periodic cell about " + num(height) + " m high at shear.axial_strain = " + num(c.axialStrain) +
                    ", below the " + num(need) + " m the largest body needs not to reach its own image (bounding diameter " + num(2 * rMax) +
                    " m): more bodies, or a smaller final strain");
    return height;
}

}  // namespace

/// The loose specimen and the first forces (the time step's stability, initial overlaps), after
/// the memory check; errors name the config (no file exists yet).
void TriaxialRun::Impl::placeSpecimen(const std::vector<int>& which, double L)
{
    const std::string cfg = c.path.empty() ? "triaxial" : c.path;
    const TriaxialEstimate est = estimateTriaxialRun(c, shapes, which, setup.availableMemoryBytes > 0 ? setup.availableMemoryBytes : availableMemoryBytes());
    checkMemory(est, c);
    if (setup.estimate) setup.estimate(est);
    doing = "placing " + std::to_string(which.size()) + " bodies";
    placeTriaxialSpecimen(*sim, c, shapes, which, L, [this](std::size_t placed, std::size_t total) {
        cb.checkStop("while placing the specimen: nothing written");
        cb.report({"placing", "", double(placed), double(total), "bodies", -1, ""});
    });
    setAreas();
    doing = "computing the first forces of " + std::to_string(which.size()) + " bodies";
    try {
        sim->computeForces();
    } catch (const Error& e) {
        const bool dt = std::string(e.what()).find("stability limit") != std::string::npos;
        throw Error(cfg + ": " + e.what() + (dt ? " (lower integration.time_step_factor, now " + num(c.timeStepFactor) + ")" : ""));
    }
}

void TriaxialRun::Impl::build(bool resume)
{
    // Every check that can fail comes before the first file: folder, checkpoint,
    // shapes, memory, the time step's stability and initial overlaps (computeForces).
    checkRunFolder(dir, resume);
    if (c.breakage && setup.engine)
        throw Error((c.path.empty() ? std::string("triaxial") : c.path) + ": breakage.enabled: grain breakage runs on lsgrain's own engine only "
                    "(`lsgrain triaxial`): the LIGGGHTS route keeps its atoms' shapes fixed and cannot add fragments with shapes of their own");
    if (!c.defaultedSections.empty()) lsgrain::warn(cb.warn, defaultedSectionsLine(c, dir + "/effective_config.toml"));
    configJson = effectiveConfigJson(c);
    const std::string cpPath = dir + "/checkpoint.bin";
    if (resume && !std::filesystem::exists(cpPath)) throw Error(cpPath + ": no checkpoint to resume from");
    std::unique_ptr<std::istream> cp;
    if (resume) cp = openTriaxialCheckpoint(cpPath, c);  // checksum and config, before use
    doing = "loading the shape library (" + std::to_string(c.files.size()) + " files)";
    ShapeLibraryOptions so;
    so.grid = c.grid, so.scale = c.scale, so.scales = c.fileScales, so.density = c.density * c.densityScaling, so.nodes = c.nodes, so.resolution = c.resolution;
    so.units = parseLengthUnit(c.units);
    density = so.density;
    shapes = loadShapeLibrary(c.files, so);
    std::vector<int> which;
    const int n = c.count > 0 ? c.count : c.copies * int(shapes.size());
    doing = "listing " + std::to_string(n) + " bodies";
    for (int i = 0; i < n; ++i) which.push_back(i % int(shapes.size()));
    for (int s : which) solidVolume += shapes[std::size_t(s)]->volume();
    d50 = medianDiameter(shapes, which);
    if (c.periodic()) {
        // Legal but not bulk: a cell a couple of grains high locks into a column through its images
        // (27 spheres sheared to eps1 = 0.3 in a cell 1.6 D high reached 7.5 MPa axially).
        const double height = checkPeriodicSize(c, shapes, which, solidVolume);
        if (height < 3 * d50)
            lsgrain::warn(cb.warn, "the periodic cell ends the shear about " + num(height) + " m high, " + num(height / d50) +
                                       " D50: below ~3 D50 it can lock into a column (more bodies)");
    }
    if (c.breakage) {
        std::vector<double> d;
        for (int s : which) {
            d.push_back(std::cbrt(6 * shapes[std::size_t(s)]->volume() / M_PI));
            initialGrading.size.push_back(d.back()), initialGrading.mass.push_back(shapes[std::size_t(s)]->mass());
        }
        try {
            breakage = std::make_unique<GrainBreakage>(c.breakageOptions, d);
        } catch (const Error& e) {
            throw Error((c.path.empty() ? std::string("triaxial") : c.path) + ": breakage.min_fragment_diameter: " + e.what());
        }
    }
    SimulationOptions o;
    o.timeStepFactor = c.timeStepFactor;
    o.localDamping = c.localDamping;
    sim = std::make_unique<Simulation>(shapes, std::make_shared<LinearContactLaw>(c.law), o);
    servo.target = c.confining, servo.alpha = c.servoAlpha, servo.maxSpeed = c.servoMaxSpeed;
    servo.validate();
    const double L = std::cbrt(solidVolume / c.solidFraction);
    std::vector<double> times;
    if (resume) {  // bodies and walls come from the checkpoint
        doing = "reading " + cpPath;
        times = restore(*cp);
        cp.reset();
    } else {
        placeSpecimen(which, L);
    }
    doing = "writing the run folder";
    const bool created = !std::filesystem::exists(dir);
    try {
        std::error_code ec;
        std::filesystem::create_directories(dir + "/contacts", ec);
        if (ec) throw Error(dir + "/contacts: cannot create: " + ec.message());
        vtk = std::make_unique<VtkSnapshots>(dir + "/vtk", shapes);
        if (resume) ledger.restore(dir);  // refuses damaged outputs before changing any
        AtomicFile effective(dir + "/effective_config.toml");
        writeText(effective.tempPath(), effectiveConfigToml(c));
        effective.commit();
        if (resume) {
            vtk->restore(std::move(times));
            if (setup.engine) setup.engine->resume(*sim, dir), setup.engine->control(wallControl());
            return;
        }
        if (setup.engine) setup.engine->start(*sim, dir), setup.engine->control(wallControl());
        for (const auto& [name, header] : {std::pair<std::string, std::string>{"timeseries.csv", timeseriesHeader(c)}, {"micro.csv", microCsvHeader()}}) {
            writeText(dir + "/" + name, header);
            ledger.start(name, header);
        }
        snapshot();
        writeRow();
        writeSummary();
    } catch (...) {  // a half-made run folder would be taken for a run: remove what we made
        std::error_code ec;
        if (created) std::filesystem::remove_all(dir, ec);
        throw;
    }
}

bool TriaxialRun::Impl::compressed() const
{
    double ek = sim->kineticEnergy() / double(sim->bodies().size());
    if (!(ek < c.kineticRatio * c.law.kn * d50 * d50)) return false;
    for (const Wall& w : sim->walls())
        if (std::abs(w.stress() / c.confining - 1) > c.stressTolerance) return false;
    if (c.periodic()) {
        const Eigen::Matrix3d s = loveWeber(false);  // the cell's boundary stress (boundaryStress), once
        for (int a = 0; a < 3; ++a)
            if (std::abs(s(a, a) / c.confining - 1) > c.stressTolerance) return false;
    }
    return true;
}

void TriaxialRun::Impl::startShear()
{
    const Eigen::Vector3d L = box();
    const Eigen::Matrix3d lw = loveWeber(false), lww = loveWeber(true);
    for (int a = 0; a < 3; ++a) {
        auto& e = st.endCompression;
        e.walls[a] = boundaryStress(a), e.bodies[a] = lw(a, a), e.withWalls[a] = lww(a, a);
    }
    st.e0 = L.prod() / solidVolume - 1;
    st.coreSolid = coreSolid();
    st.H0 = L.z(), st.V0 = L.prod(), st.stage = TriaxialStage::Shear, st.shearStart = sim->steps();
    sim->setFriction(c.friction);
    for (int k = 0; k < int(sim->walls().size()); ++k) sim->wall(k).friction = c.wallFriction;
    if (setup.engine) setup.engine->control(wallControl());
    snapshot();
    writeSummary();
    const double I = inertialNumber(c.confining);
    if (I > 1e-3)
        lsgrain::warn(cb.warn, "inertial number " + num(I) + " at the strain rate " + num(c.strainRate) + " 1/s is above 1e-3: not quasi-static");
}

TriaxialRun::TriaxialRun(const TriaxialConfig& config, std::string dir, bool resume, const Callbacks& callbacks,
                         const TriaxialSetup& setup)
    : m_(new Impl)
{
    m_->c = config, m_->dir = std::move(dir), m_->cb = callbacks, m_->setup = setup;
    try {
        m_->build(resume);
    } catch (const std::filesystem::filesystem_error& e) {  // an Error naming the path, not "internal error"
        throw Error(fsMessage(e, m_->dir));
    } catch (const std::bad_alloc&) {
        throw Error(m_->dir + ": out of memory while " + m_->doing + " (fewer bodies, nodes or a coarser resolution)");
    }
    m_->status.stage = m_->st.stage, m_->status.steps = m_->sim->steps();
}

TriaxialRun::~TriaxialRun() = default;

const Simulation& TriaxialRun::simulation() const { return *m_->sim; }
const TriaxialStatus& TriaxialRun::status() const { return m_->status; }
TriaxialResult TriaxialRun::result() const { return m_->result(); }

void TriaxialRun::run(const Callbacks& callbacks)
{
    m_->cb = callbacks;
    try {
        runSteps();
    } catch (const std::filesystem::filesystem_error& e) {
        throw Error(fsMessage(e, m_->dir));
    } catch (const std::bad_alloc&) {
        throw Error(m_->dir + ": out of memory at step " + std::to_string(m_->sim->steps()));
    }
}

void TriaxialRun::Impl::stopIfAsked()
{
    if (!cb.stopping()) return;
    checkpoint();
    throw Interrupted("interrupted at step " + std::to_string(sim->steps()) + ": checkpoint written in " + dir + ", resume continues it");
}

void TriaxialRun::Impl::reportProgress(std::chrono::steady_clock::time_point t0, long s0)
{
    const long n = sim->steps();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    status.stage = st.stage, status.steps = n, status.stepsPerSecond = wall > 0 ? double(n - s0) / wall : 0;
    const double eps1 = axialStrain();
    status.axialStrain = eps1;
    status.remainingSeconds = st.stage == TriaxialStage::Shear && status.stepsPerSecond > 0 ? (c.axialStrain - eps1) / (c.strainRate * sim->dt()) / status.stepsPerSecond : -1;
    cb.report(progressOf(status, c));
}

void TriaxialRun::Impl::controlBoundary(double dt)
{
    const bool compression = st.stage == TriaxialStage::Compression;
    if (c.periodic()) {  // the cell's strain rates: sigma_0 on every axis, or on the lateral ones with z at the shear rate
        const CellServo cs{c.confining, c.servoAlpha, c.servoMaxSpeed};
        sim->setVelocityGradient(triaxialCellGradient(cs, !compression, c.strainRate * st.H0, loveWeber(false), sim->cellModulus(), box(), dt));
        return;
    }
    if (compression) {
        for (int k = 0; k < kBoxWalls; ++k) servo.control(sim->wall(k), dt);
    } else {
        for (int k = kWallMinusX; k <= kWallPlusY; ++k) servo.control(sim->wall(k), dt);  // lateral: sigma_0
        sim->wall(kWallBottom).velocity.setZero();
        sim->wall(kWallTop).velocity = c.strainRate * st.H0 * sim->walls()[kWallTop].normal;
    }
}

TriaxialWallControl TriaxialRun::Impl::wallControl() const
{
    TriaxialWallControl w;
    w.stage = st.stage, w.servo = servo;
    w.topSpeed = c.strainRate * st.H0;
    const bool compression = st.stage == TriaxialStage::Compression;
    w.friction = compression ? 0.0 : c.friction, w.wallFriction = compression ? 0.0 : c.wallFriction;
    return w;
}

void TriaxialRun::runSteps()
{
    Impl& m = *m_;
    if (m.setup.engine) {
        runEngineSteps();
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const long s0 = m.sim->steps();
    while (m.st.stage != TriaxialStage::Done) {
        m.stopIfAsked();
        Simulation& sim = *m.sim;
        const double dt = sim.dt();  // set when the forces were first computed
        m.controlBoundary(dt);
        sim.step();
        const long n = sim.steps();
        if (m.breakage && n % m.c.breakageOptions.checkEvery == 0) m.breakGrains();
        m.setAreas();
        if (n % m.c.outputEvery == 0) m.writeRow();
        // Bodies with every contact snapshot, so the force chains analyze draws from them always have
        // their bodies at the same time in ParaView.
        if ((m.c.vtkEvery > 0 && n % m.c.vtkEvery == 0) || (m.c.contactsEvery > 0 && n % m.c.contactsEvery == 0)) m.snapshot();
        if (m.st.stage == TriaxialStage::Compression && n % 100 == 0 && m.compressed()) {
            m.writeRow();
            m.startShear();
        } else if (m.st.stage == TriaxialStage::Compression && n >= m.c.maxCompressionSteps) {
            throw Error("isotropic compression did not settle in " + std::to_string(n) + " steps (isotropic.max_steps)");
        } else if (m.st.stage == TriaxialStage::Shear && m.axialStrain() >= m.c.axialStrain) {
            m.writeRow();
            m.snapshot();
            m.st.stage = TriaxialStage::Done;
        }
        if (n % m.c.checkpointEvery == 0 || m.st.stage == TriaxialStage::Done) m.checkpoint();
        m.status.stage = m.st.stage, m.status.steps = n;
        if (m.cb.progress && n % 100 == 0) m.reportProgress(t0, s0);
    }
    m.status.stage = TriaxialStage::Done;
    m.writeSummary();
}

void TriaxialRun::runEngineSteps()
{
    // The loop above in chunks between the steps where it looks at the state: every 100 steps
    // (the compression criterion, progress), rows, snapshots, checkpoints and the shear's end.
    Impl& m = *m_;
    TriaxialEngine& engine = *m.setup.engine;
    const auto t0 = std::chrono::steady_clock::now();
    const long s0 = m.sim->steps();
    auto due = [](long n, long every) { return every > 0 && n % every == 0; };
    while (m.st.stage != TriaxialStage::Done) {
        m.stopIfAsked();
        Simulation& sim = *m.sim;
        const long n0 = sim.steps();
        long chunk = 100 - n0 % 100;
        for (long every : {m.c.outputEvery, m.c.vtkEvery, m.c.contactsEvery, m.c.checkpointEvery})
            if (every > 0) chunk = std::min(chunk, every - n0 % every);
        if (m.st.stage == TriaxialStage::Shear) {  // the top wall moves at a constant speed: steps to the final strain
            const double left = m.c.axialStrain * m.st.H0 - (m.st.H0 - m.box().z());
            chunk = std::max(1L, std::min(chunk, long(std::ceil(left / (m.c.strainRate * m.st.H0 * sim.dt()))) ));
        }
        engine.run(chunk);
        const long n = n0 + chunk;
        // The contacts (gathered from every rank) only where a row, a snapshot or a stage change reads them.
        bool withContacts = due(n, m.c.outputEvery) || due(n, m.c.vtkEvery) || due(n, m.c.contactsEvery);
        auto copy = [&](bool contacts) {
            engine.copyState(sim, contacts);
            m.setAreas();
            withContacts = contacts;
        };
        copy(withContacts);
        if (due(n, m.c.outputEvery)) m.writeRow();
        if (due(n, m.c.vtkEvery) || due(n, m.c.contactsEvery)) m.snapshot();
        if (m.c.periodic() && m.st.stage == TriaxialStage::Compression && n % 100 == 0 && !withContacts) copy(true);  // compressed(): the cell's stress
        if (m.st.stage == TriaxialStage::Compression && n % 100 == 0 && m.compressed()) {
            if (!withContacts) copy(true);
            m.writeRow();
            m.startShear();
        } else if (m.st.stage == TriaxialStage::Compression && n >= m.c.maxCompressionSteps) {
            throw Error("isotropic compression did not settle in " + std::to_string(n) + " steps (isotropic.max_steps)");
        } else if (m.st.stage == TriaxialStage::Shear && m.axialStrain() >= m.c.axialStrain) {
            if (!withContacts) copy(true);
            m.writeRow();
            m.snapshot();
            m.st.stage = TriaxialStage::Done;
        }
        if (due(n, m.c.checkpointEvery) || m.st.stage == TriaxialStage::Done) m.checkpoint();
        m.status.stage = m.st.stage, m.status.steps = n;
        if (m.cb.progress && n % 100 == 0) m.reportProgress(t0, s0);
    }
    m.status.stage = TriaxialStage::Done;
    m.writeSummary();
}

}  // namespace lsgrain
