// The second side of a contact: a body index b >= 0, or wall w stored as b = -1 - w (one int,
// as in checkpoints and contact snapshot files). These name the encoding wherever it is made or
// read; ContactRecord and ContactSample also answer withWall() and wall().
#pragma once

namespace lsgrain {

constexpr int wallSide(int wall) { return -1 - wall; }  ///< the b of a contact with wall `wall`
constexpr bool isWallSide(int b) { return b < 0; }
constexpr int wallOfSide(int b) { return -1 - b; }      ///< the wall of a wall side (isWallSide(b))

}  // namespace lsgrain
