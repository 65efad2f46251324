#include "lsgrain/liggghts/liggghts_engine.h"
#include "lsgrain/dem/box_walls.h"
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/fix_lsgrain_cell.h"
#include "lsgrain/liggghts/fix_lsgrain_nve.h"
#include "lsgrain/liggghts/fix_lsgrain_walls.h"
#include "lsgrain/liggghts/pair_lsgrain.h"
#include "lsgrain/liggghts/styles.h"

#include "lsgrain/error.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vdb_file.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace lsgrain {
namespace {

constexpr int kWallWidth = 6;   // point3, normal3
constexpr int kCellWidth = 21;  // H (9), origin (3), velocity gradient (9), then 3 image counts per body

void appendCell(std::vector<double>& d, const Simulation& sim)
{
    const PeriodicCell& c = sim.cell();
    d.insert(d.end(), c.H.data(), c.H.data() + 9);
    d.insert(d.end(), c.origin.data(), c.origin.data() + 3);
    d.insert(d.end(), c.velocityGradient.data(), c.velocityGradient.data() + 9);
    for (const Eigen::Vector3i& k : sim.images()) d.insert(d.end(), {double(k[0]), double(k[1]), double(k[2])});
}

PeriodicCell cellOf(const double* d)
{
    PeriodicCell c;
    std::copy(d, d + 9, c.H.data());
    std::copy(d + 9, d + 12, c.origin.data());
    std::copy(d + 12, d + 21, c.velocityGradient.data());
    return c;
}

std::string vec(const Eigen::Vector3d& v)
{
    return exactNumber(v[0]) + " " + exactNumber(v[1]) + " " + exactNumber(v[2]);
}

// fix lsgrain/walls with the six planes (point, normal each) of `walls`.
std::string wallsCommand(const double* walls)
{
    std::string c = "fix lsgrain_walls all lsgrain/walls";
    for (int w = 0; w < 6; ++w) {
        const double* d = walls + kWallWidth * w;
        c += " plane " + vec({d[0], d[1], d[2]}) + " " + vec({d[3], d[4], d[5]});
    }
    return c;
}

}  // namespace

std::string LiggghtsEngine::restartPath(const std::string& dir, long step) { return dir + "/liggghts/restart_" + std::to_string(step) + ".bin"; }

LiggghtsEngine::LiggghtsEngine(MPI_Comm comm, const LiggghtsEngineOptions& o) : comm_(comm), o_(o)
{
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
}

LiggghtsEngine::~LiggghtsEngine()
{
    if (leader() && !ended_) {
        Message m;
        m.op = kEnd;
        broadcast(m);
    }
    delete lmp_;
}

void LiggghtsEngine::broadcast(Message& m) const
{
    int n[2] = {m.op, int(m.numbers.size())};
    MPI_Bcast(n, 2, MPI_INT, 0, comm_);
    m.op = n[0];
    m.numbers.resize(std::size_t(n[1]));
    if (n[1] > 0) MPI_Bcast(m.numbers.data(), n[1], MPI_DOUBLE, 0, comm_);
    broadcastStrings(comm_, m.strings);
}

void LiggghtsEngine::serve()
{
    for (;;) {
        Message m;
        broadcast(m);
        if (m.op == kEnd) break;
        execute(m);
    }
    ended_ = true;
}

void LiggghtsEngine::execute(const Message& m)
{
    switch (m.op) {
    case kStart: doStart(m); break;
    case kResume: doResume(m); break;
    case kControl: doControl(m); break;
    case kRun:
        // Every run does LIGGGHTS's full setup (a write_restart in between migrates atoms without
        // their forces); after the first, the setup puts the last step's forces back instead of
        // computing its own, so the chunks continue as one run (fix_lsgrain_nve.h).
        command("run " + std::to_string(long(m.numbers[0])) + " post no");
        keepForces(true);
        break;
    case kCopy: doCopy(m.numbers[0] != 0); break;
    case kSave: doSave(m.strings[0]); break;
    default: break;
    }
}

void LiggghtsEngine::keepForces(bool on)
{
    pair_->skipSetup = on;
    if (walls_) walls_->skipSetup = on;
    if (cell_) cell_->skipSetup = on;
    dynamic_cast<FixLsgrainNve*>(lmp_->modify->fix[lmp_->modify->find_fix("lsgrain_nve")])->keepForces = on;
}

void LiggghtsEngine::command(const std::string& line)
{
    lmp_->input->one(line.c_str());
}

void LiggghtsEngine::open(const std::string& dir)
{
    dir_ = dir;
    const std::string log = dir + "/liggghts/log.liggghts";
    const char* args[] = {"lsgrain-liggghts", "-log", log.c_str(), "-screen", "none"};
    lmp_ = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(args), comm_);
    registerLiggghtsStyles(lmp_);
}

std::string LiggghtsEngine::pairStyleCommand(const std::string& dir, double margin) const
{
    // pair_style lsgrain with the run's law (friction 0 until control() says otherwise): built by
    // the leader, sent to every rank. The text is the pair's restart record too (pair_lsgrain.h).
    LiggghtsPairSettings s;
    s.library = dir + "/liggghts/shapes.txt", s.density = o_.density, s.nodes = o_.nodes, s.law = o_.law;
    s.friction = 0, s.bothDirections = o_.bothDirections, s.margin = margin;
    std::string ps = "pair_style lsgrain";
    for (const std::string& a : pairSettingsArguments(s)) ps += " " + a;
    return ps;
}

void LiggghtsEngine::defineIntegrator(const Damping& damping)
{
    command("fix lsgrain_nve all lsgrain/nve");
    dynamic_cast<FixLsgrainNve*>(lmp_->modify->fix[lmp_->modify->find_fix("lsgrain_nve")])->damping = damping;
}

void LiggghtsEngine::defineCell()
{
    command("fix lsgrain_cell all lsgrain/cell");  // after read_restart: the fix takes its cell back
    cell_ = dynamic_cast<FixLsgrainCell*>(lmp_->modify->fix[lmp_->modify->find_fix("lsgrain_cell")]);
}

void LiggghtsEngine::defineStyles(const std::string& pairStyle, double dt)
{
    command(pairStyle);
    command("pair_coeff * *");
    pair_ = dynamic_cast<PairLsgrain*>(lmp_->force->pair);
    command("timestep " + exactNumber(dt));
}

void LiggghtsEngine::start(const Simulation& sim, const std::string& dir)
{
    const std::string abs = std::filesystem::absolute(dir).lexically_normal().string();
    std::filesystem::create_directories(abs + "/liggghts");
    {  // the shape library, as pair_style lsgrain reads it
        std::string lib = "# the shapes of " + abs + ", as loaded by lsgrain (level sets in m); line t is atom type t\n";
        for (std::size_t k = 0; k < sim.shapes().size(); ++k) {
            const std::string name = "shape_" + std::to_string(k) + ".vdb";
            writeVdb(abs + "/liggghts/" + name, {sim.shape(int(k)).grid().deepCopy()});
            lib += name + "\n";
        }
        writeTextFile(abs + "/liggghts/shapes.txt", lib);
    }
    Message m;
    m.op = kStart;
    m.numbers = {sim.dt(), sim.nodeMargin(), double(sim.bodies().size()), double(sim.shapes().size()), double(sim.steps()), sim.time(),
                 o_.damping.local, o_.damping.global, sim.periodic() ? 1.0 : 0.0};
    time_ = sim.time(), dt_ = sim.dt();
    for (const Body& b : sim.bodies()) {
        m.numbers.push_back(b.shape);
        for (int k = 0; k < 3; ++k) m.numbers.push_back(b.x[k]);
        m.numbers.insert(m.numbers.end(), {b.q.w(), b.q.x(), b.q.y(), b.q.z()});
        for (int k = 0; k < 3; ++k) m.numbers.push_back(b.v[k]);
        for (int k = 0; k < 3; ++k) m.numbers.push_back(b.w[k]);
    }
    if (sim.periodic()) appendCell(m.numbers, sim);
    for (const Wall& w : sim.walls())
        for (const Eigen::Vector3d* v : {&w.point, &w.normal})
            for (int k = 0; k < 3; ++k) m.numbers.push_back((*v)[k]);
    m.strings = {abs, pairStyleCommand(abs, sim.nodeMargin())};
    broadcast(m);
    execute(m);
}

void LiggghtsEngine::doStart(const Message& m)
{
    open(m.strings[0]);
    const double dt = m.numbers[0];  // m.numbers[1], the margin, is in the pair_style command
    const int n = int(m.numbers[2]), types = int(m.numbers[3]);
    steps0_ = long(m.numbers[4]);
    const Damping damping{m.numbers[6], m.numbers[7]};
    const bool periodic = m.numbers[8] != 0;
    const double* bodies = &m.numbers[9];
    const double* walls = bodies + kBodyWidth * n;  // or the cell
    Eigen::Vector3d lo, hi;
    if (periodic) {  // the cell is LIGGGHTS's box (fix lsgrain/cell pads it)
        const PeriodicCell cell = cellOf(walls);
        lo = cell.origin, hi = cell.origin + cell.H.diagonal();
    } else {  // the walls' box, shrink-wrapped, with room to move
        lo = Eigen::Vector3d(walls[0], walls[2 * kWallWidth + 1], walls[4 * kWallWidth + 2]);
        hi = Eigen::Vector3d(walls[kWallWidth], walls[3 * kWallWidth + 1], walls[5 * kWallWidth + 2]);
        const Eigen::Vector3d pad = 0.05 * (hi - lo);
        lo -= pad, hi += pad;
    }
    for (const char* c : {"units si", "atom_style hybrid granular ellipsoid", "atom_modify map array sort 0 0", periodic ? "boundary p p p" : "boundary m m m",
                          "newton off", "communicate single vel yes"})
        command(c);
    command("region lsgrain_box block " + exactNumber(lo.x()) + " " + exactNumber(hi.x()) + " " + exactNumber(lo.y()) + " " +
            exactNumber(hi.y()) + " " + exactNumber(lo.z()) + " " + exactNumber(hi.z()) + " units box");
    command("create_box " + std::to_string(types) + " lsgrain_box");
    for (int k = 0; k < n; ++k) {
        const double* b = bodies + kBodyWidth * k;
        command("create_atoms " + std::to_string(int(b[0]) + 1) + " single " + vec({b[1], b[2], b[3]}) + " units box");
    }
    command("set atom * shape 1 1 1");  // every atom gets its ellipsoid bonus: the quaternion
    defineStyles(m.strings[1], dt);
    command("reset_timestep " + std::to_string(steps0_));
    // The exact state (create_atoms rounds nothing, but quaternions, velocities and masses go in here).
    auto* atom = lmp_->atom;
    auto* av = static_cast<LAMMPS_NS::AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    double rmin = 1e300;
    for (const auto& s : pair_->shapes()) rmin = std::min(rmin, s->boundingRadius());
    for (int i = 0; i < atom->nlocal; ++i) {
        const double* d = bodies + kBodyWidth * (atom->tag[i] - 1);
        Body b;
        b.shape = int(d[0]), b.x = {d[1], d[2], d[3]}, b.q = Eigen::Quaterniond(d[4], d[5], d[6], d[7]), b.v = {d[8], d[9], d[10]}, b.w = {d[11], d[12], d[13]};
        const Shape& s = pair_->shapeOfType(b.shape + 1);
        auto& bonus = av->bonus[atom->ellipsoid[i]];
        const Eigen::Vector3d I = s.principalInertia();  // the inertia-equivalent ellipsoid's semi-axes, for dumps
        const double m5 = 2.5 / s.mass();
        bonus.shape[0] = std::sqrt(std::max(m5 * (I[1] + I[2] - I[0]), 0.0));
        bonus.shape[1] = std::sqrt(std::max(m5 * (I[0] + I[2] - I[1]), 0.0));
        bonus.shape[2] = std::sqrt(std::max(m5 * (I[0] + I[1] - I[2]), 0.0));
        bonus.quat[0] = b.q.w(), bonus.quat[1] = b.q.x(), bonus.quat[2] = b.q.y(), bonus.quat[3] = b.q.z();
        const Eigen::Vector3d L = angularMomentum(b, I);
        for (int k = 0; k < 3; ++k) atom->x[i][k] = b.x[k], atom->v[i][k] = b.v[k], atom->omega[i][k] = b.w[k], atom->angmom[i][k] = L[k];
        atom->radius[i] = s.boundingRadius();
        atom->rmass[i] = s.mass();
    }
    command("neighbor " + exactNumber(0.1 * rmin) + " bin");  // Simulation's broad-phase skin
    command("neigh_modify delay 0 every 1 check yes");
    defineIntegrator(damping);
    if (periodic) {
        defineCell();
        cell_->setCell(cellOf(walls));
        const double* k = walls + kCellWidth;
        for (int i = 0; i < atom->nlocal; ++i) {
            const double* ki = k + 3 * (atom->tag[i] - 1);
            atom->image[i] = FixLsgrainCell::packImage({int(ki[0]), int(ki[1]), int(ki[2])});
        }
    } else {
        command(wallsCommand(walls));
        walls_ = dynamic_cast<FixLsgrainWalls*>(lmp_->modify->fix[lmp_->modify->find_fix("lsgrain_walls")]);
        walls_->setBoxAreas(true);
    }
    command("thermo_modify lost error");
}

void LiggghtsEngine::resume(const Simulation& sim, const std::string& dir)
{
    const std::string abs = std::filesystem::absolute(dir).lexically_normal().string();
    const std::string path = restartPath(abs, sim.steps());
    if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no LIGGGHTS restart file for the checkpoint's step " + std::to_string(sim.steps()));
    Message m;
    m.op = kResume;
    m.numbers = {sim.dt(), sim.nodeMargin(), double(sim.steps()), sim.time(), o_.damping.local, o_.damping.global, sim.periodic() ? 1.0 : 0.0};
    time_ = sim.time(), dt_ = sim.dt();
    for (const Wall& w : sim.walls())
        for (const Eigen::Vector3d* v : {&w.point, &w.normal})
            for (int k = 0; k < 3; ++k) m.numbers.push_back((*v)[k]);
    m.strings = {abs, path, pairStyleCommand(abs, sim.nodeMargin())};
    broadcast(m);
    execute(m);
}

void LiggghtsEngine::doResume(const Message& m)
{
    open(m.strings[0]);
    steps0_ = long(m.numbers[2]);
    command("read_restart " + m.strings[1]);
    command("newton off");  // not kept in LIGGGHTS's restart files
    command("communicate single vel yes");
    defineStyles(m.strings[2], m.numbers[0]);
    double rmin = 1e300;
    for (const auto& s : pair_->shapes()) rmin = std::min(rmin, s->boundingRadius());
    command("neighbor " + exactNumber(0.1 * rmin) + " bin");
    command("neigh_modify delay 0 every 1 check yes");
    defineIntegrator({m.numbers[4], m.numbers[5]});
    if (m.numbers[6] != 0) {
        defineCell();  // read_restart gives the cell, its gradient, stress and modulus and the image flags back
    } else {  // the same walls: read_restart gives their positions, velocities and per-atom histories back
        command(wallsCommand(&m.numbers[7]));
        walls_ = dynamic_cast<FixLsgrainWalls*>(lmp_->modify->fix[lmp_->modify->find_fix("lsgrain_walls")]);
        walls_->setBoxAreas(true);
    }
    command("thermo_modify lost error");
    keepForces(true);  // the restart file holds the last step's forces
    if (lmp_->update->ntimestep != steps0_)
        throw Error(m.strings[1] + ": restart at step " + std::to_string(lmp_->update->ntimestep) + ", the checkpoint at " + std::to_string(steps0_));
}

void LiggghtsEngine::control(const TriaxialWallControl& c)
{
    Message m;
    m.op = kControl;
    m.numbers = {double(stageNumber(c.stage)), c.servo.target, c.servo.alpha, c.servo.maxSpeed, c.servo.minStiffness, c.topSpeed, c.friction, c.wallFriction};
    broadcast(m);
    execute(m);
}

void LiggghtsEngine::doControl(const Message& m)
{
    const auto& d = m.numbers;
    const bool shear = d[0] != stageNumber(TriaxialStage::Compression);
    ServoWall servo;
    servo.target = d[1], servo.alpha = d[2], servo.maxSpeed = d[3], servo.minStiffness = d[4];
    pair_->setFriction(d[6]);
    if (cell_) {  // TriaxialRun::controlBoundary's cell servo, on sigma_0 = the walls' target
        cell_->setControl(CellServo{servo.target, servo.alpha, servo.maxSpeed}, shear, d[5]);
        return;
    }
    for (int w = kWallMinusX; w <= kWallTop; ++w) {
        walls_->setFriction(w, d[7]);
        if (!shear || w <= kWallPlusY) walls_->setServo(w, servo);  // in shear the lateral walls only
    }
    if (shear) {
        walls_->setVelocity(kWallBottom, Eigen::Vector3d::Zero());
        walls_->setVelocity(kWallTop, d[5] * walls_->walls()[kWallTop].normal);
    }
}

void LiggghtsEngine::run(long n)
{
    for (long k = 0; k < n; ++k) time_ += dt_;  // as Simulation::step adds it up
    Message m;
    m.op = kRun;
    m.numbers = {double(n)};
    broadcast(m);
    execute(m);
}

LiggghtsEngineSeries::~LiggghtsEngineSeries()
{
    int more = 0;
    MPI_Bcast(&more, 1, MPI_INT, 0, comm_);
}

std::shared_ptr<LiggghtsEngine> LiggghtsEngineSeries::next()
{
    int more = 1;
    MPI_Bcast(&more, 1, MPI_INT, 0, comm_);
    return std::make_shared<LiggghtsEngine>(comm_, o_);
}

void LiggghtsEngineSeries::serve(MPI_Comm comm)
{
    for (;;) {
        int more = 0;
        MPI_Bcast(&more, 1, MPI_INT, 0, comm);
        if (!more) return;
        LiggghtsEngine(comm).serve();
    }
}

}  // namespace lsgrain
