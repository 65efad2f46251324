// The asperity benchmark: APSS curvature timed per scan, against MeshLab's "Colorize curvature
// (APSS)" run by meshlabserver (under xvfb-run) on the same file with every parameter of ours.
// MeshLab's time includes its start-up, load and save. Units: s.
#pragma once
#include "lsgrain/error.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace lsgrain {

/// The MeshLab filter script (.mlx) with our APSS parameters.
const char* meshlabApssScript();

struct AsperityBench {
    std::size_t triangles = 0;
    double load = 0, apss = 0;    ///< s: loadMesh, apssCurvatures
    double concaveFraction = 0;   ///< of the curvatures (asperity/apss_curvature.h)
};

/// Loads `path` and times apssCurvatures on it (threads as the caller's TBB limit).
AsperityBench benchAsperityFile(const std::string& path);

/// meshlabserver in a temporary folder holding the filter script (removed with the object).
class MeshlabApss {
public:
    /// True when meshlabserver and xvfb-run are on the PATH.
    static bool available();
    MeshlabApss();
    ~MeshlabApss();
    MeshlabApss(const MeshlabApss&) = delete;
    MeshlabApss& operator=(const MeshlabApss&) = delete;
    /// Wall seconds of one run on `path`; a failed run is a warning naming the file.
    double run(const std::string& path, const WarningSink& warnings) const;

private:
    std::filesystem::path tmp_;
};

}  // namespace lsgrain
