// The second side of a contact: a body index b >= 0, or wall w stored as b = -1 - w (one int,
// as in checkpoints and contact snapshot files). These name the encoding wherever it is made or
// read; ContactRecord and ContactSample also answer withWall() and wall().
#pragma once

namespace lsgrain {

constexpr int wallSide(int wall) { return -1 - wall; }  ///< the b of a contact with wall `wall`
constexpr bool isWallSide(int b) { return b < 0; }
constexpr int wallOfSide(int b) { return -1 - b; }      ///< the wall of a wall side (isWallSide(b))

/// The six walls of the triaxial box (triaxial/triaxial_specimen.h places them in this order):
/// -x, +x, -y, +y, bottom (-z), top (+z). Wall 2a + 1 is the + face of axis a.
enum BoxWall : int { kWallMinusX = 0, kWallPlusX = 1, kWallMinusY = 2, kWallPlusY = 3, kWallBottom = 4, kWallTop = 5 };
constexpr int plusWall(int axis) { return 2 * axis + 1; }

}  // namespace lsgrain
