#include "lsgrain/dem/cell_servo.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

void CellServo::validate() const
{
    if (!(target >= 0 && std::isfinite(target))) throw Error("cell servo: target stress must be >= 0 (Pa)");
    if (!(alpha > 0 && alpha <= 1)) throw Error("cell servo: alpha must lie in (0, 1]");
    if (!(maxSpeed > 0 && std::isfinite(maxSpeed))) throw Error("cell servo: maximum speed must be positive (m/s)");
}

double CellServo::strainRate(double sigma, double modulus, double length, double dt) const
{
    if (!(length > 0 && dt > 0)) throw Error("cell servo: the axis length (m) and time step (s) must be positive");
    const double err = target - sigma, cap = maxSpeed / length;
    const double rate = modulus > 0 ? -alpha * err / (modulus * dt) : (err > 0 ? -cap : cap);
    return std::clamp(rate, -cap, cap);
}

}  // namespace lsgrain
