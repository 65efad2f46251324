// The critical state of a triaxial run, as the run (summary.json) and its analysis (analyze)
// average it: every row or snapshot of the shear stage with axial strain eps1 >= this.
#pragma once

namespace lsgrain {

constexpr double kCriticalStateStrain = 0.4;  ///< eps1 from which the shear is at critical state

}  // namespace lsgrain
