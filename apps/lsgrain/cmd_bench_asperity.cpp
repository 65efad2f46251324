// lsgrain bench asperity MESH...: APSS curvature time per scan (threads as -j), against MeshLab's
// "Colorize curvature (APSS)" run by meshlabserver on the same file in the same invocation when
// meshlabserver and xvfb-run are installed (its time includes start-up, load and save).
#include "commands.h"
#include "terminal.h"

#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/error.h"
#include "lsgrain/mesh/load_mesh.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tbb/global_control.h>
#include <unistd.h>

namespace lsgrain::cli {
namespace {

const char* kMlx = R"MLX(<!DOCTYPE FilterScript>
<FilterScript>
 <filter name="Colorize curvature (APSS)">
  <Param type="RichFloat" value="10" name="FilterScale"/>
  <Param type="RichFloat" value="0.0001" name="ProjectionAccuracy"/>
  <Param type="RichInt" value="15" name="MaxProjectionIters"/>
  <Param type="RichFloat" value="1" name="SphericalParameter"/>
  <Param type="RichEnum" value="0" name="CurvatureType" enum_val0="Mean" enum_val1="Gauss" enum_val2="K1" enum_val3="K2" enum_val4="ApproxMean" enum_cardinality="5"/>
  <Param type="RichBool" value="false" name="SelectionOnly"/>
 </filter>
</FilterScript>
)MLX";

}  // namespace

void addAsperityBench(CLI::App& bench)
{
    auto* cmd = bench.add_subcommand("asperity", "APSS curvature per scan vs MeshLab's filter (when installed)");
    auto inputs = std::make_shared<std::vector<std::string>>();
    auto printMlx = std::make_shared<bool>(false);
    cmd->add_option("inputs", *inputs, "mesh files");
    cmd->add_flag("--print-mlx", *printMlx, "print the MeshLab filter script (every parameter of ours) and exit");
    cmd->callback([inputs, printMlx] {
        if (*printMlx) {
            std::fputs(kMlx, stdout);
            return;
        }
        if (inputs->empty()) throw Error("bench asperity: no mesh file given");
        const bool meshlab = std::system("command -v meshlabserver >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") == 0;
        const auto tmp = std::filesystem::temp_directory_path() / ("lsgrain-bench-apss-" + std::to_string(::getpid()));
        std::filesystem::create_directories(tmp);
        std::ofstream(tmp / "apss.mlx") << kMlx;
        const int threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
        std::printf("%-24s %9s %9s %8s %10s %8s\n", "file", "triangles", "load s", "APSS s", "MeshLab s", "ratio");
        for (const auto& f : *inputs) {
            auto t0 = std::chrono::steady_clock::now();
            const LoadedMesh lm = loadMesh(f);
            const double tLoad = secondsSince(t0);
            t0 = std::chrono::steady_clock::now();
            const ApssCurvatures c = apssCurvatures(lm.mesh);
            const double tApss = secondsSince(t0);
            double tMl = 0;
            if (meshlab) {
                const std::string cmdline = "cd '" + tmp.string() + "' && xvfb-run -a meshlabserver -i '" +
                                            std::filesystem::absolute(f).string() + "' -o out.ply -m vq -s apss.mlx >/dev/null 2>&1";
                t0 = std::chrono::steady_clock::now();
                if (std::system(cmdline.c_str()) != 0) std::fprintf(stderr, "lsgrain: warning: meshlabserver failed on %s\n", f.c_str());
                tMl = secondsSince(t0);
            }
            std::printf("%-24s %9zu %9.3f %8.3f %10.3f %7.2fx   (concave fraction %.3f)\n",
                        std::filesystem::path(f).filename().c_str(), lm.mesh.triangles.size(), tLoad, tApss, tMl,
                        meshlab ? tMl / tApss : 0.0, concaveFraction(c));
        }
        std::printf("RESULT bench asperity threads=%d meshlab=%s (ratio = MeshLab wall / our APSS wall)\n", threads,
                    meshlab ? "yes" : "absent");
        std::filesystem::remove_all(tmp);
    });
}

}  // namespace lsgrain::cli
