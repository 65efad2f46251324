#include "lsgrain/dem/servo_wall.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

void ServoWall::validate() const
{
    if (!(target >= 0 && std::isfinite(target))) throw Error("servo wall: target stress must be >= 0 (Pa)");
    if (!(alpha > 0 && alpha <= 1)) throw Error("servo wall: alpha must lie in (0, 1]");
    if (!(maxSpeed > 0 && std::isfinite(maxSpeed))) throw Error("servo wall: maximum speed must be positive (m/s)");
    if (!(minStiffness >= 0 && std::isfinite(minStiffness))) throw Error("servo wall: minimum stiffness must be >= 0 (N/m)");
}

void ServoWall::control(Wall& w, double dt) const
{
    if (!(w.area > 0)) throw Error("servo wall: the wall needs an area (m^2)");
    const double k = std::max(w.stiffness, minStiffness);
    const double err = target - w.stress();
    double v = k > 0 ? alpha * err * w.area / (k * dt) : (err > 0 ? maxSpeed : -maxSpeed);
    v = std::clamp(v, -maxSpeed, maxSpeed);
    w.velocity = v * w.normal;
}

}  // namespace lsgrain
