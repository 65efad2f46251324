#include "lsgrain/triaxial/run_estimate.h"

#include "lsgrain/dem/contact_law.h"
#include "lsgrain/error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tbb/task_arena.h>
#include <unistd.h>

namespace lsgrain {
namespace {

// Calibration (docs/triaxial.md "Checks before anything is written"): the examples' peak RSS,
// 116 MB (48 particles; estimate 120 MB) and 569 MB (1,000; estimate ~600 MB); in shear the
// simulation held 4.7 kB per body (Simulation::memoryBytes) and each shape's VTK mesh had
// ~0.47 A/dx^2 vertices. The bodies_N.vtp snapshot of every body's mesh dominates.
constexpr double kBodyBytes = 2048;          // body state, forces, broad phase, contact records and snapshot rows
constexpr double kContactsPerBody = 8;       // candidate contacts (skin) per body, walls included
constexpr double kContactBytes = 512;        // one contact: poses, history, geometry
constexpr double kNearFraction = 0.05;       // of a shape's nodes listed near one contact, both sides
constexpr double kVerticesPerArea = 0.5;     // VTK mesh vertices per (surface area / dx^2), adaptivity 0.05
constexpr double kSnapshotVertexBytes = 300; // bodies_N.vtp: 48 B/vertex + 2 x 40 B/triangle, x2.4 in the writer
constexpr double kProgramBytes = 64e6;       // libraries, TBB and OpenVDB pools
constexpr double kSecondsPerNodeStep = 6e-9; // 6 us per particle-step at 1,000 nodes on 2 threads

std::string bytes(double b)
{
    char s[32];
    if (b >= 1e9) std::snprintf(s, sizeof s, "%.3g GB", b / 1e9);
    else std::snprintf(s, sizeof s, "%.3g MB", b / 1e6);
    return s;
}

std::string duration(double s)
{
    char b[32];
    if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 7200) std::snprintf(b, sizeof b, "%.0f min", s / 60);
    else if (s < 3 * 86400) std::snprintf(b, sizeof b, "%.1f h", s / 3600);
    else std::snprintf(b, sizeof b, "%.1f days", s / 86400);
    return b;
}

}  // namespace

double availableMemoryBytes()
{
    std::ifstream f("/proc/meminfo");
    std::string key;
    double kb = 0;
    std::string unit;
    while (f >> key >> kb >> unit)
        if (key == "MemAvailable:") return kb * 1024;
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? double(pages) * double(page) : 0;
}

TriaxialEstimate estimateTriaxialRun(const TriaxialConfig& c, const std::vector<std::shared_ptr<const Shape>>& shapes,
                                     const std::vector<int>& which, double available)
{
    TriaxialEstimate e;
    e.bodies = which.size();
    e.availableBytes = available;
    e.shapeBytes = kProgramBytes;
    std::vector<double> vertices(shapes.size());  // of each shape's VTK mesh
    double mMin = 1e300, aMin = 1e300;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const Shape& sh = *shapes[s];
        double area = 0;
        for (const auto& n : sh.nodes()) area += n.area, aMin = std::min(aMin, n.area);
        vertices[s] = kVerticesPerArea * area / (sh.voxelSize() * sh.voxelSize());
        e.shapeBytes += double(sh.grid().memUsage()) + double(sh.nodes().size()) * (sizeof(SurfaceNode) + sizeof(NodeCluster)) + 60 * vertices[s];
    }
    for (int s : which) {
        const Shape& sh = *shapes[std::size_t(s)];
        mMin = std::min(mMin, sh.mass());
        e.stateBytes += kBodyBytes + kContactsPerBody * (kContactBytes + kNearFraction * double(sh.nodes().size()) * 8);
        e.snapshotBytes += kSnapshotVertexBytes * vertices[std::size_t(s)];
    }
    const double k = LinearContactLaw(c.law).minimumStiffness(aMin);
    e.dt = which.empty() || !(k > 0) ? 0 : c.timeStepFactor * std::sqrt(mMin / k);  // as Simulation::validateStart
    e.shearSteps = e.dt > 0 ? c.axialStrain / (c.strainRate * e.dt) : 0;
    e.threads = std::max(1, tbb::this_task_arena::max_concurrency());
    e.shearSeconds = e.shearSteps * double(e.bodies) * kSecondsPerNodeStep * std::max(100, c.nodes) * 2.0 / e.threads;
    return e;
}

std::string describe(const TriaxialEstimate& e)
{
    char s[300];
    std::snprintf(s, sizeof s, "%zu bodies: ~%s of memory (%s available); dt %.3g s, the shear alone ~%.3g steps, ~%s on %d threads", e.bodies,
                  bytes(e.memoryBytes()).c_str(), bytes(e.availableBytes).c_str(), e.dt, e.shearSteps, duration(e.shearSeconds).c_str(), e.threads);
    return s;
}

void checkMemory(const TriaxialEstimate& e, const TriaxialConfig& c)
{
    if (!(e.availableBytes > 0) || e.memoryBytes() <= e.availableBytes) return;
    throw Error((c.path.empty() ? std::string("triaxial") : c.path) + ": " + std::to_string(e.bodies) + " bodies need ~" + bytes(e.memoryBytes()) +
                " (state " + bytes(e.stateBytes) + ", VTK snapshot " + bytes(e.snapshotBytes) + ", shapes " + bytes(e.shapeBytes) + "), only " +
                bytes(e.availableBytes) + " of memory is available: fewer bodies (shapes.count), nodes or a coarser resolution");
}

void checkRunFolder(const std::string& dir, bool resume)
{
    namespace fs = std::filesystem;
    if (dir.empty()) throw Error("the run folder name is empty");
    std::error_code ec;
    const fs::path p(dir);
    if (fs::exists(p, ec)) {
        if (!fs::is_directory(p, ec)) throw Error(dir + ": exists and is not a folder (the run folder)");
        if (!resume && fs::exists(p / "checkpoint.bin", ec)) throw Error(dir + ": holds a run already (use --resume, or another folder)");
        if (::access(dir.c_str(), W_OK | X_OK) != 0) throw Error(dir + ": the run folder is not writable: " + std::strerror(errno));
        return;
    }
    fs::path a = p.parent_path();  // the nearest existing parent: a writable folder
    while (!a.empty() && !fs::exists(a, ec)) a = a.parent_path();
    if (a.empty()) a = ".";
    if (!fs::is_directory(a, ec)) throw Error(dir + ": cannot create the run folder: " + a.string() + " is not a folder");
    if (::access(a.c_str(), W_OK | X_OK) != 0) throw Error(dir + ": cannot create the run folder in " + a.string() + ": " + std::strerror(errno));
}

}  // namespace lsgrain
