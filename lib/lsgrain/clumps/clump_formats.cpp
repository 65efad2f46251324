#include "lsgrain/clumps/clump_formats.h"

#include <cstdio>

namespace lsgrain {
namespace {

std::string g(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

std::string xyzr(const ClumpSphere& s, const char* sep)
{
    return g(s.centre[0]) + sep + g(s.centre[1]) + sep + g(s.centre[2]) + sep + g(s.radius);
}

}  // namespace

std::string clumpSpheresCsv(const ClumpBody& b)
{
    std::string out = "x_m,y_m,z_m,r_m\n";
    for (const auto& s : b.spheres) out += xyzr(s, ",") + "\n";
    return out;
}

std::string liggghtsSpheres(const ClumpBody& b)
{
    std::string out;
    for (const auto& s : b.spheres) out += xyzr(s, " ") + "\n";
    return out;
}

std::string liggghtsTemplate(const ClumpBody& b, const std::string& sphereFile)
{
    const Eigen::Matrix3d& I = b.inertia;
    return "# lsgrain clump " + b.name + ": " + std::to_string(b.spheres.size()) + " spheres (m), volume " + g(b.volume) +
           " m^3; mass (kg) and inertia (kg m^2, about the centroid) of the union of spheres\n"
           "fix pts_" + b.name + " all particletemplate/multisphere 15485863 atom_type 1 density constant " + g(b.density) +
           " nspheres " + std::to_string(b.spheres.size()) + " ntry 1000000 spheres file " + sphereFile + " scale 1.0 type 1 mass " +
           g(b.density * b.volume) + " inertia_tensor " + g(I(0, 0)) + " " + g(I(0, 1)) + " " + g(I(0, 2)) + " " + g(I(1, 1)) + " " +
           g(I(1, 2)) + " " + g(I(2, 2)) + " use_density\n";
}

std::string yadeClump(const ClumpBody& b)
{
    std::string out = "# lsgrain clump " + b.name + " for YADE: spheres ((x, y, z) m, r m), the union's volume (m^3) and\n"
                      "# inertia (kg m^2, principal, about its centroid) at DENSITY kg/m^3. Run alone: yade -n -x FILE\n"
                      "try:\n    from yade import *\n    from yade import utils\nexcept ImportError:  # outside yade: the data only\n    pass\n\n";
    out += "SPHERES = [\n";
    for (const auto& s : b.spheres)
        out += "    ((" + g(s.centre[0]) + ", " + g(s.centre[1]) + ", " + g(s.centre[2]) + "), " + g(s.radius) + "),\n";
    out += "]\nVOLUME = " + g(b.volume) + "\nDENSITY = " + g(b.density) + "\nINERTIA = (" + g(b.inertia(0, 0)) + ", " +
           g(b.inertia(1, 1)) + ", " + g(b.inertia(2, 2)) + ")\n\n";
    out +=
        "def add_clump(position=(0, 0, 0), material=-1):\n"
        "    \"\"\"Append the clump at `position` (m); returns (clump id, YADE's own mass of it, kg). Mass and\n"
        "    inertia are then set to the union's (YADE's discretized estimate is coarser).\"\"\"\n"
        "    p = Vector3(*position)\n"
        "    cid, members = O.bodies.appendClumped([utils.sphere(p + Vector3(*c), r, material=material) for c, r in SPHERES], discretization=20)\n"
        "    clump = O.bodies[cid]\n"
        "    own = clump.state.mass\n"
        "    clump.state.mass = DENSITY * VOLUME\n"
        "    clump.state.inertia = Vector3(*sorted(INERTIA))\n"
        "    return cid, own\n\n"
        "if __name__ in ('__main__', 'yade'):  # yade -n -x FILE runs it as 'yade'\n"
        "    mat = O.materials.append(FrictMat(density=DENSITY))\n"
        "    cid, own = add_clump(material=mat)\n"
        "    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),\n"
        "                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),\n"
        "                 NewtonIntegrator(gravity=(0, 0, -9.81))]\n"
        "    O.dt = 0.5 * utils.PWaveTimeStep()\n"
        "    O.run(10, True)\n"
        "    c = O.bodies[cid]\n"
        "    print('lsgrain clump: %d spheres, YADE mass %.6g kg, union mass %.6g kg, z %.6g m after %d steps' % (len(SPHERES), own, c.state.mass, c.state.pos[2], O.iter))\n";
    return out;
}

std::string pfcClumpTemplate(const ClumpBody& b)
{
    const double inv = 1.0 / b.density;  // PFC's template inertia is for unit density
    const Eigen::Matrix3d& I = b.inertia;
    std::string out = "; lsgrain clump " + b.name + ": " + std::to_string(b.spheres.size()) +
                      " pebbles (radius m, centre m), volume m^3, inertia per unit density m^5\n";
    out += "clump template create name '" + b.name + "' ...\n    pebbles " + std::to_string(b.spheres.size()) + " ...\n";
    for (const auto& s : b.spheres)
        out += "    " + g(s.radius) + " " + g(s.centre[0]) + " " + g(s.centre[1]) + " " + g(s.centre[2]) + " ...\n";
    out += "    volume " + g(b.volume) + " ...\n    inertia " + g(I(0, 0) * inv) + " " + g(I(1, 1) * inv) + " " + g(I(2, 2) * inv) + " " +
           g(I(0, 1) * inv) + " " + g(I(0, 2) * inv) + " " + g(I(1, 2) * inv) + " ...\n    position-centroid " +
           g(b.centroid[0]) + " " + g(b.centroid[1]) + " " + g(b.centroid[2]) + "\n";
    return out;
}

}  // namespace lsgrain
