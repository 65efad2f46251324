#include "lsgrain/bench/asperity_bench.h"
#include "lsgrain/bench/stopwatch.h"

#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/mesh/load_mesh.h"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace lsgrain {

const char* meshlabApssScript()
{
    return R"MLX(<!DOCTYPE FilterScript>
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
}

AsperityBench benchAsperityFile(const std::string& path)
{
    AsperityBench b;
    Stopwatch clock;
    const LoadedMesh lm = loadMesh(path);
    b.load = clock.seconds();
    b.triangles = lm.mesh.triangles.size();
    clock.restart();
    const ApssCurvatures c = apssCurvatures(lm.mesh);
    b.apss = clock.seconds();
    b.concaveFraction = concaveFraction(c);
    return b;
}

bool MeshlabApss::available()
{
    return std::system("command -v meshlabserver >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") == 0;
}

MeshlabApss::MeshlabApss() : tmp_(std::filesystem::temp_directory_path() / ("lsgrain-bench-apss-" + std::to_string(::getpid())))
{
    std::filesystem::create_directories(tmp_);
    std::ofstream(tmp_ / "apss.mlx") << meshlabApssScript();
}

MeshlabApss::~MeshlabApss()
{
    std::error_code ec;
    std::filesystem::remove_all(tmp_, ec);
}

double MeshlabApss::run(const std::string& path, const WarningSink& warnings) const
{
    const std::string cmdline = "cd '" + tmp_.string() + "' && xvfb-run -a meshlabserver -i '" + std::filesystem::absolute(path).string() +
                                "' -o out.ply -m vq -s apss.mlx >/dev/null 2>&1";
    const Stopwatch clock;
    if (std::system(cmdline.c_str()) != 0) warn(warnings, "meshlabserver failed on " + path);
    return clock.seconds();
}

}  // namespace lsgrain
