#include "lsgrain/dem/love_weber.h"
#include "lsgrain/dem/contact_side.h"

#include "lsgrain/error.h"

namespace lsgrain {

Eigen::Matrix3d loveWeberStress(const std::vector<ContactRecord>& contacts, const std::vector<Body>& bodies, double volume, bool walls)
{
    if (!(volume > 0)) throw Error("Love-Weber stress: the volume must be positive (m^3)");
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (const ContactRecord& c : contacts) {
        const Eigen::Vector3d f = c.fn + c.ft, xa = bodies[std::size_t(c.a)].x;
        if (!c.withWall())
            s += f * (xa - (bodies[std::size_t(c.b)].x + c.shift)).transpose();  // b's image in a periodic cell
        else if (walls)
            s += f * (xa - c.point).transpose();
    }
    return s / volume;
}

}  // namespace lsgrain
