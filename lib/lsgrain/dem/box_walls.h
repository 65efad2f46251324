// The box of six walls that holds the paper's specimen (section 4.2; triaxial/triaxial_specimen.h
// places them): walls in the order BoxWall names, wall 2a the - face and 2a + 1 the + face of
// axis a, each normal pointing into the box. Units: m, m^2.
#pragma once
#include "lsgrain/dem/wall.h"

#include <Eigen/Core>
#include <vector>

namespace lsgrain {

enum BoxWall : int { kWallMinusX = 0, kWallPlusX = 1, kWallMinusY = 2, kWallPlusY = 3, kWallBottom = 4, kWallTop = 5 };
constexpr int kBoxWalls = 6;
constexpr int minusWall(int axis) { return 2 * axis; }
constexpr int plusWall(int axis) { return 2 * axis + 1; }
constexpr int wallAxis(int wall) { return wall / 2; }

/// Edge lengths of the box (m); `w` holds the six walls.
inline Eigen::Vector3d boxSize(const std::vector<Wall>& w)
{
    return {w[kWallPlusX].point.x() - w[kWallMinusX].point.x(), w[kWallPlusY].point.y() - w[kWallMinusY].point.y(),
            w[kWallTop].point.z() - w[kWallBottom].point.z()};
}

/// The box's corner of least x, y, z (m).
inline Eigen::Vector3d boxCorner(const std::vector<Wall>& w)
{
    return {w[kWallMinusX].point.x(), w[kWallMinusY].point.y(), w[kWallBottom].point.z()};
}

/// Area of the box face that wall `wall` is (m^2), for a box of edge lengths L.
inline double boxFaceArea(const Eigen::Vector3d& L, int wall)
{
    const int a = wallAxis(wall);
    return L[(a + 1) % 3] * L[(a + 2) % 3];
}

}  // namespace lsgrain
