// redistanceBand (abrasion/band_redistance.h) against OpenVDB's LevelSetTracker::track(), which
// runs the same scheme through accessor stencils, and against the exact distance of a sphere.
#include "lsgrain/abrasion/band_redistance.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetTracker.h>

namespace {

const openvdb::Vec3d kCentre(0.0011, -0.0004, 0.0007);
constexpr double kR = 0.03, kDx = 2 * kR / 50;

/// A sphere level set whose values are scaled by 1.3 within the band (|grad phi| = 1.3 there).
openvdb::FloatGrid::Ptr stretchedSphere()
{
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(kR), openvdb::Vec3f(kCentre), float(kDx), 5.0f);
    const float bg = g->background();
    for (auto it = g->tree().beginValueOn(); it; ++it) it.setValue(std::max(-bg, std::min(bg, 1.3f * *it)));
    return g;
}

/// Mean |phi - exact distance| over active voxels within `reach` voxels of the surface, in voxels.
double distanceError(const openvdb::FloatGrid& g, double reach)
{
    double sum = 0;
    int n = 0;
    for (auto it = g.cbeginValueOn(); it; ++it) {
        const double exact = (g.indexToWorld(it.getCoord()) - kCentre).length() - kR;
        if (std::abs(exact) > reach * kDx) continue;
        sum += std::abs(*it - exact) / kDx;
        ++n;
    }
    return sum / n;
}

}  // namespace

TEST_CASE("redistanceBand restores a distance field as LevelSetTracker does", "[abrasion][redistance]")
{
    openvdb::initialize();
    auto ours = stretchedSphere(), ref = stretchedSphere();
    const double before = distanceError(*ours, 2.0);
    lsgrain::RedistanceWorkspace work;
    for (int k = 0; k < 4; ++k) {
        lsgrain::redistanceBand(*ours, 3, work);
        openvdb::tools::LevelSetTracker<openvdb::FloatGrid> tracker(*ref);
        tracker.track();
    }
    const double errOurs = distanceError(*ours, 2.0), errRef = distanceError(*ref, 2.0);
    // The two differ only in float rounding and WENO's epsilon (ours is in voxel units).
    double maxDiff = 0;
    auto acc = ref->getConstAccessor();
    for (auto it = ours->cbeginValueOn(); it; ++it)
        if (std::abs(*it) < 2 * kDx) maxDiff = std::max(maxDiff, double(std::abs(*it - acc.getValue(it.getCoord()))) / kDx);
    std::printf("stretched sphere (|grad phi| 1.3): mean distance error within 2 voxels %.4f -> ours %.4f, tracker %.4f; "
                "max |ours - tracker| %.2e voxel; active voxels %llu vs %llu\n",
                before, errOurs, errRef, maxDiff, (unsigned long long)ours->activeVoxelCount(),
                (unsigned long long)ref->activeVoxelCount());
    CHECK(before > 0.2);           // the test field is far from a distance field to start with
    CHECK(errOurs < 0.05);         // 12 Euler steps of 0.3 voxel reach the 2-voxel shell
    CHECK(errOurs < 1.5 * errRef + 0.01);
    CHECK(maxDiff < 0.05);
    // Same band: dilation by one face layer, then trimming at the background value.
    CHECK(double(ours->activeVoxelCount()) == Approx(double(ref->activeVoxelCount())).epsilon(0.01));
}

TEST_CASE("redistanceBand grows the band into tiles when the surface moves", "[abrasion][redistance]")
{
    openvdb::initialize();
    // A sphere's band, then the field shifted by 2 voxels (the surface moved inward by 2 voxels):
    // the inner band edge must follow into the interior tile region.
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(kR), openvdb::Vec3f(kCentre), float(kDx), 5.0f);
    const float bg = g->background();
    for (auto it = g->tree().beginValueOn(); it; ++it) it.setValue(std::min(bg, *it + float(2 * kDx)));
    for (int k = 0; k < 6; ++k) lsgrain::redistanceBand(*g);
    // Every voxel within 4.5 voxels of the new surface (radius R - 2 dx) is active afterwards.
    const double R = kR - 2 * kDx;
    int missing = 0, checked = 0;
    const openvdb::CoordBBox box(openvdb::Coord::round(g->worldToIndex(kCentre - openvdb::Vec3d(R + 6 * kDx))),
                                 openvdb::Coord::round(g->worldToIndex(kCentre + openvdb::Vec3d(R + 6 * kDx))));
    auto acc = g->getConstAccessor();
    for (auto c = box.begin(); c; ++c) {
        const double d = (g->indexToWorld(*c) - kCentre).length() - R;
        if (std::abs(d) > 4.5 * kDx) continue;
        ++checked;
        if (!acc.isValueOn(*c)) ++missing;
    }
    std::printf("band after a 2-voxel move: %d of %d voxels within 4.5 voxels inactive; mean error %.4f voxel\n",
                missing, checked, [&] {
                    double s = 0;
                    int n = 0;
                    for (auto it = g->cbeginValueOn(); it; ++it) {
                        const double d = (g->indexToWorld(it.getCoord()) - kCentre).length() - R;
                        if (std::abs(d) < 2 * kDx) s += std::abs(*it - d) / kDx, ++n;
                    }
                    return s / n;
                }());
    CHECK(checked > 10000);
    CHECK(missing == 0);
}
