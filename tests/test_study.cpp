// Shape study (study/shape_study.h, study/study_outputs.h, study/grading.h).
#include "support.h"

#include "lsgrain/error.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/study/grading.h"
#include "lsgrain/study/study_outputs.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST_CASE("study of a sphere: no concave vertex, r_a = R/2 at every level", "[study]")
{
    const double R0 = 0.02;
    const auto grid = lsgrain::makeParticle(test::asLoaded(test::scaled(test::icosphere(4), Eigen::Vector3d::Constant(R0))), {});
    lsgrain::StudyOptions o;
    o.abrasion.levelsPct = {10, 30};
    const auto s = lsgrain::studyParticle(*grid, o);
    REQUIRE(s.levels.size() == 3);
    for (const auto& lv : s.levels) {
        // The sphere's radius at this loss: R0 (1 - loss)^(1/3); r_a = 1/(k1 + k2) = R/2.
        const double R = R0 * std::cbrt(1 - lv.massLossPct / 100);
        std::printf("study sphere at %4.1f %%: concave fraction %.4f, r_a p10/p50/p90 %.3f/%.3f/%.3f of R/2\n", lv.targetPct,
                    lv.concaveFraction, lv.raP10 / (R / 2), lv.raP50 / (R / 2), lv.raP90 / (R / 2));
        CHECK(lv.concaveFraction == 0.0);
        CHECK(lv.raP50 == Approx(R / 2).epsilon(0.02));  // level-set surface at N = 50: curvature within 2 %
        CHECK(lv.raP10 > 0.9 * R / 2);
        CHECK(lv.raP90 < 1.1 * R / 2);
        double sum = 0;
        for (double h : lv.raHistogram) sum += h;
        CHECK(sum == Approx(1.0).epsilon(1e-9));  // every convex vertex falls in 0.1 mm .. 1 m
    }
}

TEST_CASE("study outputs: tables, meshes and size distribution", "[study]")
{
    const double R0 = 0.02;
    lsgrain::StudyOptions o;
    o.abrasion.levelsPct = {10};
    std::vector<lsgrain::ParticleStudy> studies;
    for (double scale : {1.0, 2.0}) {
        auto g = lsgrain::makeParticle(test::asLoaded(test::scaled(test::icosphere(4), Eigen::Vector3d::Constant(R0 * scale))), {});
        studies.push_back(lsgrain::studyParticle(*g, o));
        studies.back().name = scale == 1.0 ? "small" : "large";
    }
    const fs::path dir = fs::temp_directory_path() / "lsgrain_test_study";
    fs::remove_all(dir);
    lsgrain::writeStudyOutputs(dir.string(), studies, nlohmann::json{{"test", true}}.dump(1) + "\n");
    for (const char* f : {"study.csv", "study.json", "ra_histograms.csv", "psd.csv", "settings.json", "meshes/small_A10.0.ply",
                          "meshes/large_A00.0.ply"})
        CHECK(fs::exists(dir / f));
    // psd: the small sphere holds 1/9 of the volume (radius ratio 2 -> volume ratio 8).
    std::ifstream psd(dir / "psd.csv");
    std::string header, row1, row2;
    std::getline(psd, header);
    std::getline(psd, row1);
    std::getline(psd, row2);
    CHECK(header == "deq_m,volume_m3,cumulative_passing_pct");
    const double p1 = std::stod(row1.substr(row1.rfind(',') + 1)), p2 = std::stod(row2.substr(row2.rfind(',') + 1));
    CHECK(p1 == Approx(100.0 / 9).epsilon(0.01));
    CHECK(p2 == Approx(100.0));
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().rfind(".study.staging", 0) != 0);
    fs::remove_all(dir);
}

TEST_CASE("grading files: read, and bad ones refused naming the file and line", "[study]")
{
    const fs::path f = fs::temp_directory_path() / "lsgrain_test_grading.csv";
    auto write = [&](const std::string& text) { std::ofstream(f) << text; };
    write("sieve_mm,lower_pct,upper_pct\n22.4,0,3\n31.5,1,25\n");
    const auto g = lsgrain::readGrading(f.string());
    REQUIRE(g.size() == 2);
    CHECK(g[1].sieveMm == 31.5);
    CHECK(g[1].upperPct == 25);
    write("sieve,lo,hi\n1,2,3\n");
    CHECK_THROWS_WITH(lsgrain::readGrading(f.string()), Catch::Contains("header"));
    write("sieve_mm,lower_pct,upper_pct\n22.4,5,3\n");
    CHECK_THROWS_WITH(lsgrain::readGrading(f.string()), Catch::Contains("line 2") && Catch::Contains("lower_pct <= upper_pct"));
    write("sieve_mm,lower_pct,upper_pct\n31.5,0,3\n22.4,1,25\n");
    CHECK_THROWS_WITH(lsgrain::readGrading(f.string()), Catch::Contains("increase"));
    fs::remove(f);
    CHECK_THROWS_WITH(lsgrain::readGrading(f.string()), Catch::Contains(f.string()));
}

TEST_CASE("shared scans at 0 and 30 %: fewer concave vertices, larger asperity radii, alpha_p falls", "[study][scans][long]")
{
    const std::string root = test::sharedScans();
    if (root.empty()) return;
    std::vector<double> ra0, ra30;
    int n = 0;
    for (const auto& e : fs::directory_iterator(fs::path(root) / "eesd-epfl-spherical-harmonics" / "scans")) {
        if (e.path().extension() != ".stl") continue;
        const auto grid = lsgrain::makeParticle(lsgrain::loadMesh(e.path().string()), {});
        lsgrain::StudyOptions o;
        o.abrasion.levelsPct = {30};
        const auto s = lsgrain::studyParticle(*grid, o);
        const auto &a = s.levels.front(), &b = s.levels.back();
        std::printf("%-7s concave %.3f -> %.3f, r_a p50 %.2f -> %.2f mm, alpha_p %.1f -> %.1f deg\n",
                    e.path().filename().c_str(), a.concaveFraction, b.concaveFraction, 1e3 * a.raP50, 1e3 * b.raP50,
                    a.shape.indices.alphaPDeg, b.shape.indices.alphaPDeg);
        CHECK(b.concaveFraction < a.concaveFraction);                          // paper Figs. 5-6
        CHECK(b.shape.indices.alphaPDeg < a.shape.indices.alphaPDeg);          // Fig. 4c
        ra0.push_back(a.raP50);
        ra30.push_back(b.raP50);
        ++n;
    }
    std::sort(ra0.begin(), ra0.end());
    std::sort(ra30.begin(), ra30.end());
    REQUIRE(n > 0);
    std::printf("median over %d scans of the median r_a: %.2f -> %.2f mm\n", n, 1e3 * ra0[n / 2], 1e3 * ra30[n / 2]);
    CHECK(ra30[n / 2] > ra0[n / 2]);  // the r_a distribution moves to larger radii
}
