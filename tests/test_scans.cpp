// Real scans (../shared/data/scans): level-set results against the exact polyhedral computation.
#include "support.h"

#include "lsgrain/shape/measure.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

struct Scan {
    std::string path;
    lsgrain::LengthUnit units;
};

std::vector<Scan> scans()
{
    std::vector<Scan> out;
    const std::string root = test::sharedScans();
    if (root.empty()) return out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const std::string ext = e.path().extension().string(), stem = e.path().stem().string();
        // The ibois set ships each stone as PLY and STL; take the STL. Units per its SOURCE.md.
        if (ext != ".stl") continue;
        const bool mm = stem.find("E34") != std::string::npos || stem.find("A0") != std::string::npos;
        out.push_back({e.path().string(), mm ? lsgrain::LengthUnit::mm : lsgrain::LengthUnit::m});
    }
    std::sort(out.begin(), out.end(), [](const Scan& a, const Scan& b) { return a.path < b.path; });
    return out;
}

}  // namespace

TEST_CASE("real scans: level set agrees with the exact polyhedral computation", "[scans]")
{
    const auto all = scans();
    if (all.empty()) return;  // note printed by sharedScans()
    lsgrain::ParticleOptions opts;  // N = 50
    for (const auto& s : all) {
        INFO(s.path);
        lsgrain::MeshLoadOptions load;
        load.units = s.units;
        const auto lm = lsgrain::loadMesh(s.path, load);
        const auto exact = test::polyhedral(lm.mesh, 4);
        const auto r = lsgrain::measureLoadedMesh(lm, opts);
        std::printf("%-28s V %+.3f %%  F %.3f/%.3f  E %.3f/%.3f  alpha_p %.2f/%.2f deg\n",
                    fs::path(s.path).filename().c_str(), 100 * (r.mass.volume / exact.volume - 1),
                    r.indices.flakiness, exact.flakiness, r.indices.elongation, exact.elongation,
                    r.indices.alphaPDeg, exact.alphaPDeg);
        // Acceptance limits: volume within 1 %, F and E within 0.02, alpha_p within 2 deg of the exact shape.
        CHECK(r.mass.volume == Approx(exact.volume).epsilon(0.01));
        CHECK(r.indices.flakiness == Approx(exact.flakiness).margin(0.02));
        CHECK(r.indices.elongation == Approx(exact.elongation).margin(0.02));
        CHECK(r.indices.alphaPDeg == Approx(exact.alphaPDeg).margin(2.0));
        // Centroid within a tenth of a voxel.
        CHECK((r.mass.centroid - exact.centroid).norm() < 0.1 * r.voxelSize);
    }
}

TEST_CASE("real scan: a face-flipped copy gives the same results", "[scans]")
{
    const auto all = scans();
    if (all.empty()) return;
    const auto& s = all.front();
    lsgrain::MeshLoadOptions load;
    load.units = s.units;
    const auto lm = lsgrain::loadMesh(s.path, load);
    lsgrain::Mesh raw = lsgrain::readMeshFile(s.path, lsgrain::metresPer(s.units));
    lsgrain::flipWinding(raw);
    lsgrain::LoadedMesh flipped;
    flipped.source = s.path;
    flipped.mesh = lsgrain::cleanMesh(raw, s.path, {}, flipped.report);
    CHECK(flipped.report.insideOutFlipped);
    const auto a = lsgrain::measureLoadedMesh(lm, {}), b = lsgrain::measureLoadedMesh(flipped, {});
    // Flipping back restores the very same triangles: results agree to rounding.
    CHECK(b.mass.volume == Approx(a.mass.volume).epsilon(1e-12));
    CHECK(b.indices.alphaPDeg == Approx(a.indices.alphaPDeg).epsilon(1e-12));
    CHECK(b.indices.flakiness == Approx(a.indices.flakiness).epsilon(1e-12));
}
