#include "fuzz_common.h"

#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/shape.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <openvdb/tools/LevelSetSphere.h>

namespace fuzz {
namespace {

std::string scratch;

void removeScratch()
{
    std::error_code ec;
    std::filesystem::remove_all(scratch, ec);
}

}  // namespace

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name)
{
    if (scratch.empty()) {
        std::string t = (std::filesystem::temp_directory_path() / "lsgrain_fuzz.XXXXXX").string();
        if (!mkdtemp(t.data())) std::abort();
        scratch = t;
        std::atexit(removeScratch);
    }
    const std::string path = scratch + "/" + name;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

std::unique_ptr<lsgrain::Simulation> checkpointSimulation(bool withBodies)
{
    using namespace lsgrain;
    openvdb::initialize();
    static const auto shapes = [] {
        std::vector<std::shared_ptr<const Shape>> s;
        for (float r : {0.010f, 0.008f}) {
            auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(r, openvdb::Vec3f(0, 0, 0), r / 8, 3.0f);
            s.push_back(std::make_shared<const Shape>(Shape::fromLevelSet(*g, {2700, 100, 1})));
        }
        return s;
    }();
    LinearLawParams p;
    p.kn = 1e5;
    SimulationOptions o;
    o.friction = 0.5;
    o.gravity = Eigen::Vector3d(0, 0, -9.81);
    auto sim = std::make_unique<Simulation>(shapes, std::make_shared<LinearContactLaw>(p), o);
    if (withBodies) {
        Body a, b;
        a.shape = 0, a.x = Eigen::Vector3d(0, 0, 0.0099);
        b.shape = 1, b.x = Eigen::Vector3d(0.0175, 0, 0.0079), b.v = Eigen::Vector3d(-0.01, 0, 0);
        sim->addBody(a), sim->addBody(b);
        Wall w;
        w.friction = 0.3, w.area = 1e-3;
        sim->addWall(w);
    }
    return sim;
}

}  // namespace fuzz
