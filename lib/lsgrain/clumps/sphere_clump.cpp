#include "lsgrain/clumps/sphere_clump.h"

#include "lsgrain/clumps/clump_coverage.h"
#include "lsgrain/clumps/interior_distance.h"
#include "lsgrain/error.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/to_mesh.h"

#include <cmath>
#include <queue>
#include <tbb/parallel_for.h>

namespace lsgrain {
namespace {

struct Entry {
    double gain;  ///< upper bound, exact when stamp is the current step
    int index, stamp;
    bool operator<(const Entry& o) const { return gain < o.gain || (gain == o.gain && index > o.index); }
};

/// The distance from the grain's surface (its iso-surface vertices) to the union, per vertex.
struct SurfaceGap {
    std::vector<Eigen::Vector3d> points;  ///< index space
    std::vector<double> gap;              ///< voxels
    void add(const Eigen::Vector3d& c, double r)
    {
        for (std::size_t n = 0; n < points.size(); ++n) gap[n] = std::min(gap[n], (points[n] - c).norm() - r);
    }
    double largest() const
    {
        double m = 0;
        for (double g : gap) m = std::max(m, g);
        return m;
    }
};

double inertiaError(const Eigen::Vector3d& clump, const Eigen::Vector3d& grain)
{
    double e = 0;
    for (int a = 0; a < 3; ++a) e = std::max(e, std::abs(clump[a] / grain[a] - 1.0));
    return e;
}

}  // namespace

Clump sphereClump(const openvdb::FloatGrid& grid, const ClumpOptions& o)
{
    validate(o);
    const double h = grid.voxelSize()[0];
    const MassProperties grain = massProperties(grid, 1.0, o.epsilonVoxels);
    const DenseField distance = interiorDistance(grid);
    const std::vector<SphereCandidate> cand = sphereCandidates(distance, h, o.minRadiusVoxels);
    if (cand.empty()) throw Error("grid '" + grid.getName() + "': no interior voxel of radius " + num(o.minRadiusVoxels) + " voxels or more");
    const openvdb::CoordBBox box(distance.origin, distance.origin + openvdb::Coord(distance.nx - 1, distance.ny - 1, distance.nz - 1));
    ClumpCoverage cover(box, h, o.epsilonVoxels);
    SurfaceGap surface;
    if (o.surfaceError > 0) {
        for (const auto& v : levelSetToMesh(grid).vertices) {
            const openvdb::Vec3d p = grid.worldToIndex(openvdb::Vec3d(v[0], v[1], v[2]));
            surface.points.emplace_back(p[0] - distance.origin[0], p[1] - distance.origin[1], p[2] - distance.origin[2]);
        }
        surface.gap.assign(surface.points.size(), std::numeric_limits<double>::max());
    }

    std::priority_queue<Entry> heap;
    for (std::size_t n = 0; n < cand.size(); ++n) {
        const double R = cand[n].r + o.epsilonVoxels + 1.01;  // a ball of radius r + the weight's reach bounds the gain
        heap.push({4.0 / 3.0 * M_PI * R * R * R, int(n), -1});
    }
    constexpr std::size_t kBatch = 8;  // fixed: the thread count does not change the choice
    const double reach = o.epsilonVoxels + 1.01;
    std::vector<SphereCandidate> placed;
    std::vector<GainBox> boxes(cand.size());
    // A gain evaluated at step t is still exact when no sphere placed since came within both reaches.
    const auto unchanged = [&](const Entry& e) {
        if (e.stamp < 0) return false;
        const SphereCandidate& c = cand[std::size_t(e.index)];
        for (std::size_t t = std::size_t(e.stamp); t < placed.size(); ++t) {
            const double dx = c.i - placed[t].i, dy = c.j - placed[t].j, dz = c.k - placed[t].k, lim = c.r + placed[t].r + 2 * reach;
            if (dx * dx + dy * dy + dz * dz < lim * lim) return false;
        }
        return true;
    };
    Clump clump;
    for (int step = 0;; ++step) {
        if (int(clump.spheres.size()) >= o.maxSpheres) { clump.stopRule = "max-spheres"; break; }
        while (!heap.empty() && heap.top().stamp != step) {
            std::vector<Entry> batch;
            while (!heap.empty() && heap.top().stamp != step && batch.size() < kBatch) {
                Entry e = heap.top();
                heap.pop();
                if (unchanged(e)) {
                    e.stamp = step;
                    heap.push(e);
                    break;
                }
                batch.push_back(e);
            }
            tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t b) { batch[b].gain = cover.gain(cand[std::size_t(batch[b].index)], &boxes[std::size_t(batch[b].index)]); });
            for (Entry& e : batch) {
                e.stamp = step;
                if (e.gain > 1e-9) heap.push(e);
            }
        }
        if (heap.empty()) { clump.stopRule = "no-gain"; break; }
        const SphereCandidate& s = cand[std::size_t(heap.top().index)];
        heap.pop();
        cover.add(s);
        placed.push_back(s);
        const openvdb::Vec3d c = grid.indexToWorld(openvdb::Vec3d(distance.origin[0] + s.i, distance.origin[1] + s.j, distance.origin[2] + s.k));
        clump.spheres.push_back({Eigen::Vector3d(c[0], c[1], c[2]), double(s.r) * h});
        if (o.volumeError > 0 && std::abs(cover.volume() / grain.volume - 1.0) <= o.volumeError) { clump.stopRule = "volume-error"; break; }
        if (o.inertiaError > 0 && inertiaError(cover.principalMoments(1.0), grain.principalMoments) <= o.inertiaError) { clump.stopRule = "inertia-error"; break; }
        if (o.surfaceError > 0) {
            surface.add(Eigen::Vector3d(s.i, s.j, s.k), s.r);
            if (surface.largest() * h <= o.surfaceError) { clump.stopRule = "surface-error"; break; }
        }
    }
    return clump;
}

void validate(const ClumpOptions& o)
{
    if (o.maxSpheres < 1) throw Error("--max-spheres " + std::to_string(o.maxSpheres) + ": must be at least 1");
    const auto fraction = [](double v, const char* name) {
        if (v != 0.0 && !(v > 0.0 && v < 1.0)) throw Error(std::string(name) + " " + num(v) + ": must lie in (0, 1)");
    };
    fraction(o.volumeError, "--volume-error");
    fraction(o.inertiaError, "--inertia-error");
    if (o.surfaceError != 0.0 && !(o.surfaceError > 0.0 && std::isfinite(o.surfaceError)))
        throw Error("--surface-error " + num(o.surfaceError) + ": must be a positive length, m");
    if (!(o.minRadiusVoxels >= 0.5 && o.minRadiusVoxels <= 100)) throw Error("--min-radius " + num(o.minRadiusVoxels) + ": must lie in [0.5, 100] voxels");
    if (!(o.epsilonVoxels >= 0.5 && o.epsilonVoxels <= 3)) throw Error("Heaviside half-width " + num(o.epsilonVoxels) + ": must lie in [0.5, 3] voxels");
}

}  // namespace lsgrain
