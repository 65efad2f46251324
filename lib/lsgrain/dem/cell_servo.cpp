#include "lsgrain/dem/cell_servo.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

double CellServo::strainRate(double sigma, double modulus, double length, double dt) const
{
    if (!(length > 0 && dt > 0)) throw Error("cell servo: the axis length (m) and time step (s) must be positive");
    const double err = target - sigma, cap = maxSpeed / length;
    const double rate = modulus > 0 ? -alpha * err / (modulus * dt) : (err > 0 ? -cap : cap);
    return std::clamp(rate, -cap, cap);
}

}  // namespace lsgrain
