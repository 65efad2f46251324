#include "liggghts_session.h"

#include "lsgrain/liggghts/styles.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "input.h"
#include "lammps.h"

#include <cstdio>

namespace lsgrain::test {

LiggghtsSession::LiggghtsSession(double h, int types, const std::string& log, const std::string& processors)
{
    const char* args[] = {"lsgrain-tests", "-log", log.c_str(), "-screen", "none"};
    lmp_ = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(args), MPI_COMM_WORLD);
    registerLiggghtsStyles(lmp_);
    char box[200];
    std::snprintf(box, sizeof box, "region box block %.17g %.17g %.17g %.17g %.17g %.17g units box", -h, h, -h, h, -h, h);
    for (const std::string& c : {std::string("units si"), std::string("atom_style hybrid granular ellipsoid"), std::string("atom_modify map array"),
                                 std::string("boundary f f f"), std::string("newton off"), std::string("communicate single vel yes"),
                                 "processors " + processors, std::string(box), "create_box " + std::to_string(types) + " box"})
        command(c);
}

LiggghtsSession::~LiggghtsSession()
{
    delete lmp_;
}

void LiggghtsSession::command(const std::string& line)
{
    lmp_->input->one(line.c_str());
}

void LiggghtsSession::addBodies(const std::vector<Body>& bodies, const std::vector<std::shared_ptr<const Shape>>& shapes)
{
    for (const Body& b : bodies) {
        char c[300];
        std::snprintf(c, sizeof c, "create_atoms %d single %.17g %.17g %.17g units box", b.shape + 1, b.x[0], b.x[1], b.x[2]);
        command(c);
    }
    command("set atom * shape 1 1 1");  // creates each atom's ellipsoid bonus (its quaternion)
    auto* atom = lmp_->atom;
    auto* av = static_cast<LAMMPS_NS::AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    for (int i = 0; i < atom->nlocal; ++i) {
        const Body& b = bodies[std::size_t(atom->tag[i] - 1)];
        const Shape& s = *shapes[std::size_t(b.shape)];
        double* q = av->bonus[atom->ellipsoid[i]].quat;
        q[0] = b.q.w(), q[1] = b.q.x(), q[2] = b.q.y(), q[3] = b.q.z();
        const Eigen::Vector3d L = angularMomentum(b, s.principalInertia());
        for (int k = 0; k < 3; ++k) {
            atom->x[i][k] = b.x[k];
            atom->v[i][k] = b.v[k];
            atom->omega[i][k] = b.w[k];
            atom->angmom[i][k] = L[k];
        }
        atom->radius[i] = s.boundingRadius();
        atom->rmass[i] = s.mass();
    }
}

std::vector<BodyState> LiggghtsSession::state() const
{
    auto* atom = lmp_->atom;
    auto* av = static_cast<LAMMPS_NS::AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    const int n = int(atom->natoms), width = 20;
    std::vector<double> mine(std::size_t(width * n), 0.0), all(mine.size(), 0.0);
    for (int i = 0; i < atom->nlocal; ++i) {
        double* d = &mine[std::size_t(width * (atom->tag[i] - 1))];
        const double* q = av->bonus[atom->ellipsoid[i]].quat;
        for (int k = 0; k < 3; ++k)
            d[k] = atom->x[i][k], d[3 + k] = atom->v[i][k], d[6 + k] = atom->omega[i][k], d[13 + k] = atom->f[i][k], d[16 + k] = atom->torque[i][k];
        for (int k = 0; k < 4; ++k) d[9 + k] = q[k];
        d[19] = atom->type[i] - 1;
    }
    MPI_Allreduce(mine.data(), all.data(), int(all.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    std::vector<BodyState> out(static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t) {
        const double* d = &all[std::size_t(width * t)];
        BodyState& s = out[std::size_t(t)];
        s.body.x = {d[0], d[1], d[2]}, s.body.v = {d[3], d[4], d[5]}, s.body.w = {d[6], d[7], d[8]};
        s.body.q = Eigen::Quaterniond(d[9], d[10], d[11], d[12]);
        s.force = {d[13], d[14], d[15]}, s.torque = {d[16], d[17], d[18]};
        s.body.shape = int(d[19]);
    }
    return out;
}

}  // namespace lsgrain::test
