// PeriodicCell: a parallelepiped that repeats in space (YADE's Cell, LAMMPS's triclinic box): the
// points origin + H s, s in [0, 1)^3, with H's columns the cell's edge vectors. It deforms
// homogeneously by a velocity gradient L (dH/dt = L H) about its centre, which stays fixed; bodies
// follow the mean flow v = L (x - centre) plus their own fluctuation (dem/simulation.h). Units: m,
// 1/s, m^3.
#pragma once
#include <Eigen/Core>

namespace lsgrain {

struct PeriodicCell {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();                 ///< columns: edge vectors, m
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();                 ///< the corner s = 0, m
    Eigen::Matrix3d velocityGradient = Eigen::Matrix3d::Zero();       ///< L, 1/s

    /// An orthorhombic cell of edge lengths `size` with its centre at `centre`.
    static PeriodicCell box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

    double volume() const { return H.determinant(); }
    /// Distance between each pair of opposite faces, m (the edge lengths of an orthorhombic cell).
    Eigen::Vector3d widths() const;
    /// Cell coordinates s of a point (s in [0, 1)^3 inside the cell).
    Eigen::Vector3d fractional(const Eigen::Vector3d& x) const;
    Eigen::Vector3d centre() const { return origin + 0.5 * H.rowwise().sum(); }
    /// The mean-flow velocity at x, m/s.
    Eigen::Vector3d flow(const Eigen::Vector3d& x) const { return velocityGradient * (x - centre()); }
    /// The map of one step dt of the flow, M = exp(L dt): H <- M H, x <- c + M (x - c) about the centre c.
    Eigen::Matrix3d stepMap(double dt) const;
    /// Deforms the cell by the step map M about its centre (the origin follows).
    void deform(const Eigen::Matrix3d& M);
    /// Moves x into the cell by whole cells, counting them in k (x + H k stays the same point);
    /// Hinv = H^-1 (the caller's, computed once per pass).
    void wrap(const Eigen::Matrix3d& Hinv, Eigen::Vector3d& x, Eigen::Vector3i& k) const;
    /// Throws lsgrain::Error unless H is finite with a positive volume and L finite.
    void validate() const;
};

/// One step dt of the cell's flow (Simulation::step, fix lsgrain/cell): the constructor deforms
/// `cell` by exp(L dt) about its centre; move() then maps a point the same way and wraps it into
/// the new cell, counting whole cells in k. One copy of the arithmetic for both engines.
class CellStep {
public:
    CellStep(PeriodicCell& cell, double dt);
    void move(Eigen::Vector3d& x, Eigen::Vector3i& k) const;

private:
    const PeriodicCell& cell_;
    bool flow_;
    Eigen::Matrix3d M_, Hinv_;
    Eigen::Vector3d c_;
};

}  // namespace lsgrain
