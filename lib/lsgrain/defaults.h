// Defaults taken from the paper's study, used wherever a caller names no value of its own.
#pragma once
#include <vector>

namespace lsgrain {

/// kg/m^3: granite-like ballast, the density of every particle unless an option or config sets one.
constexpr double kDefaultDensity = 2700.0;

/// Mass-loss levels A_l, % (paper section 3.1: A_l in {2.5, 5, 10, 20, 30} %).
inline const std::vector<double> kDefaultLevelsPct{2.5, 5, 10, 20, 30};

}  // namespace lsgrain
