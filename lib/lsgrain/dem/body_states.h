// readBodyStates: bodies from a CSV of states, one row per body, columns by header name:
// x,y,z (m), qw,qx,qy,qz (body -> world, normalised on reading), optional vx,vy,vz (m/s),
// wx,wy,wz (rad/s) and shape (index); other columns (e.g. id) are ignored. This is the format of
// ../shared/bench/yade/states. Throws lsgrain::Error naming the file and line for a missing
// column, a bad number or a zero quaternion.
#pragma once
#include "lsgrain/dem/rigid_body.h"

#include <string>
#include <vector>

namespace lsgrain {

std::vector<Body> readBodyStates(const std::string& path);

}  // namespace lsgrain
