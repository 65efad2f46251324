#include "lsgrain/triaxial/triaxial_specimen.h"

#include "lsgrain/dem/box_walls.h"
#include "lsgrain/dem/specimen.h"
#include "lsgrain/error.h"

namespace lsgrain {

void placeTriaxialSpecimen(Simulation& sim, const TriaxialConfig& c, const std::vector<std::shared_ptr<const Shape>>& shapes,
                           const std::vector<int>& which, double L, const std::function<void(std::size_t, std::size_t)>& progress)
{
    SpecimenOptions sp;
    sp.box = L, sp.seed = c.seed, sp.progress = progress;
    std::vector<Body> bodies;
    try {
        bodies = randomSpecimen(shapes, which, sp);
    } catch (const Error& e) {
        if (std::string(e.what()).rfind("specimen:", 0) != 0) throw;  // the progress callback's own (Ctrl-C)
        throw Error((c.path.empty() ? std::string("triaxial") : c.path) + ": " + e.what() + " (lower specimen.solid_fraction, now " +
                    num(c.solidFraction) + ")");
    }
    for (const Body& b : bodies) sim.addBody(b);
    if (c.periodic()) {  // the bodies' bounding spheres lie inside the box: none meets an image
        sim.setPeriodicCell(PeriodicCell::box(Eigen::Vector3d::Constant(L)));
        sim.setFriction(0);
        return;
    }
    for (int a = 0; a < 3; ++a)  // in BoxWall's order: minusWall(a), plusWall(a)
        for (const double s : {-1.0, 1.0}) {
            Wall w;
            w.normal = -s * Eigen::Vector3d::Unit(a);
            w.point = s * 0.5 * L * Eigen::Vector3d::Unit(a);
            sim.addWall(w);
        }
    sim.setFriction(0);
}

}  // namespace lsgrain
