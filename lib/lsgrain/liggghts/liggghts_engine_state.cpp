// LiggghtsEngine's state going back to the leader (copyState: bodies, image counts, cell,
// contact records, gathered over the ranks in our engine's order) and its checkpoints (save:
// LIGGGHTS restart files beside checkpoint.bin).
#include "lsgrain/liggghts/fix_lsgrain_cell.h"
#include "lsgrain/liggghts/fix_lsgrain_walls.h"
#include "lsgrain/liggghts/liggghts_engine.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "input.h"
#include "lammps.h"
#include "update.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace lsgrain {

void LiggghtsEngine::copyState(Simulation& sim, bool contacts)
{
    Message m;
    m.op = kCopy;
    m.numbers = {contacts ? 1.0 : 0.0};
    broadcast(m);
    execute(m);
    if (sim.periodic()) sim.adoptCell(cellState_, images_, modulus_);
    sim.adoptState(bodies_, wallState_, records_, steps_, time_, elastic_);
}

void LiggghtsEngine::doCopy(bool contacts)
{
    auto* atom = lmp_->atom;
    auto* av = static_cast<LAMMPS_NS::AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    const int n = int(atom->natoms);
    std::vector<double> mine(std::size_t(kBodyWidth * n), 0.0), all(rank_ == 0 ? mine.size() : 0);
    std::vector<double> image(cell_ ? std::size_t(3 * n) : 0, 0.0), images(rank_ == 0 ? image.size() : 0);
    for (int i = 0; i < atom->nlocal; ++i) {
        double* d = &mine[std::size_t(kBodyWidth * (atom->tag[i] - 1))];
        const double* q = av->bonus[atom->ellipsoid[i]].quat;
        d[0] = atom->type[i] - 1;
        for (int k = 0; k < 3; ++k) d[1 + k] = atom->x[i][k], d[8 + k] = atom->v[i][k], d[11 + k] = atom->omega[i][k];
        for (int k = 0; k < 4; ++k) d[4 + k] = q[k];
        if (cell_) {
            const Eigen::Vector3i k = FixLsgrainCell::imageOf(atom->image[i]);
            for (int c = 0; c < 3; ++c) image[std::size_t(3 * (atom->tag[i] - 1) + c)] = k[c];
        }
    }
    MPI_Reduce(mine.data(), all.data(), int(mine.size()), MPI_DOUBLE, MPI_SUM, 0, comm_);
    if (cell_) MPI_Reduce(image.data(), images.data(), int(image.size()), MPI_DOUBLE, MPI_SUM, 0, comm_);
    // Contact records: bytes (ContactRecord is plain data), gathered to the leader.
    std::vector<ContactRecord> local;
    if (contacts) {
        local = pair_->records;
        if (walls_) local.insert(local.end(), walls_->records.begin(), walls_->records.end());
    }
    const int bytes = int(local.size() * sizeof(ContactRecord));
    std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
    MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    long total = 0;
    for (int r = 0; r < size_; ++r) offsets[std::size_t(r)] = int(total), total += counts[std::size_t(r)];
    std::vector<ContactRecord> gathered(rank_ == 0 ? std::size_t(total) / sizeof(ContactRecord) : 0);
    MPI_Gatherv(local.data(), bytes, MPI_BYTE, gathered.data(), counts.data(), offsets.data(), MPI_BYTE, 0, comm_);
    double e = pair_->elasticEnergy + (walls_ ? walls_->elasticEnergy : 0.0), eAll = 0;
    MPI_Reduce(&e, &eAll, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
    if (rank_ != 0) return;
    bodies_.assign(std::size_t(n), Body{});
    for (int t = 0; t < n; ++t) {
        const double* d = &all[std::size_t(kBodyWidth * t)];
        Body& b = bodies_[std::size_t(t)];
        b.shape = int(d[0]), b.x = {d[1], d[2], d[3]}, b.q = Eigen::Quaterniond(d[4], d[5], d[6], d[7]), b.v = {d[8], d[9], d[10]}, b.w = {d[11], d[12], d[13]};
    }
    // Our engine's order: its contact list is sorted by (a, b), wall sides (b < 0) first (in a
    // periodic cell a pair touches through one image: pair_lsgrain.cpp refuses two).
    std::sort(gathered.begin(), gathered.end(), [](const ContactRecord& x, const ContactRecord& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    records_ = std::move(gathered);
    if (walls_) wallState_ = walls_->walls();
    if (cell_) {
        cellState_ = cell_->cell(), modulus_ = cell_->modulus();
        images_.resize(std::size_t(n));
        for (int t = 0; t < n; ++t) images_[std::size_t(t)] = Eigen::Vector3i(int(images[std::size_t(3 * t)]), int(images[std::size_t(3 * t + 1)]), int(images[std::size_t(3 * t + 2)]));
    }
    elastic_ = eAll;
    steps_ = long(lmp_->update->ntimestep);
}

void LiggghtsEngine::save(const std::string& dir)
{
    Message m;
    m.op = kSave;
    m.strings = {std::filesystem::absolute(dir).lexically_normal().string()};
    broadcast(m);
    execute(m);
}

void LiggghtsEngine::doSave(const std::string& dir)
{
    // write_restart to a temporary name, then the leader renames it: restart_STEP.bin, the two newest kept
    // (checkpoint.bin names the step it needs).
    const long step = long(lmp_->update->ntimestep);
    const std::string tmp = dir + "/liggghts/restart.tmp";
    command("write_restart " + tmp);
    if (rank_ != 0) return;
    std::filesystem::rename(tmp, restartPath(dir, step));
    std::vector<long> steps;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/liggghts")) {
        const std::string f = e.path().filename().string();
        if (f.rfind("restart_", 0) == 0 && f.size() > 12 && f.substr(f.size() - 4) == ".bin") steps.push_back(std::atol(f.c_str() + 8));
    }
    std::sort(steps.begin(), steps.end());
    for (std::size_t k = 0; k + 2 < steps.size(); ++k) std::filesystem::remove(restartPath(dir, steps[k]));
}

}  // namespace lsgrain
