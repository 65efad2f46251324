// lsgrain bench asperity MESH...: APSS curvature time per scan (threads as -j), against MeshLab's
// "Colorize curvature (APSS)" run by meshlabserver on the same file in the same invocation when
// meshlabserver and xvfb-run are installed (bench/asperity_bench.h).
#include "commands.h"
#include "terminal.h"

#include "lsgrain/bench/asperity_bench.h"
#include "lsgrain/error.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <tbb/global_control.h>

namespace lsgrain::cli {

void addAsperityBench(CLI::App& bench)
{
    auto* cmd = bench.add_subcommand("asperity", "APSS curvature per scan vs MeshLab's filter (when installed)");
    auto inputs = std::make_shared<std::vector<std::string>>();
    auto printMlx = std::make_shared<bool>(false);
    cmd->add_option("inputs", *inputs, "mesh files");
    cmd->add_flag("--print-mlx", *printMlx, "print the MeshLab filter script (every parameter of ours) and exit");
    cmd->callback([inputs, printMlx] {
        if (*printMlx) {
            std::fputs(meshlabApssScript(), stdout);
            return;
        }
        if (inputs->empty()) throw Error("bench asperity: no mesh file given");
        const std::unique_ptr<MeshlabApss> meshlab = MeshlabApss::available() ? std::make_unique<MeshlabApss>() : nullptr;
        const int threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
        std::printf("%-24s %9s %9s %8s %10s %8s\n", "file", "triangles", "load s", "APSS s", "MeshLab s", "ratio");
        for (const auto& f : *inputs) {
            const AsperityBench b = benchAsperityFile(f);
            const double tMl = meshlab ? meshlab->run(f, printWarning) : 0.0;
            std::printf("%-24s %9zu %9.3f %8.3f %10.3f %7.2fx   (concave fraction %.3f)\n",
                        std::filesystem::path(f).filename().c_str(), b.triangles, b.load, b.apss, tMl, meshlab ? tMl / b.apss : 0.0,
                        b.concaveFraction);
        }
        std::printf("RESULT bench asperity threads=%d meshlab=%s (ratio = MeshLab wall / our APSS wall)\n", threads,
                    meshlab ? "yes" : "absent");
    });
}

}  // namespace lsgrain::cli
