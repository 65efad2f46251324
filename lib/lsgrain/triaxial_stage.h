// TriaxialStage: the stages of the paper's triaxial protocol (section 4.2), in the order they run.
// The numbers are the `stage` column of timeseries.csv, micro.csv and contacts/, and the checkpoint's.
#pragma once

namespace lsgrain {

enum class TriaxialStage : int {
    Compression = 0,  ///< isotropic compression to sigma_0 (mu = 0)
    Shear = 1,        ///< drained triaxial shear (mu_p)
    Done = 2,
};

/// The stage's number in the files (above).
constexpr int stageNumber(TriaxialStage s) { return static_cast<int>(s); }

/// "isotropic compression", "triaxial shear", "done" (summary.json's "stage").
constexpr const char* stageTitle(TriaxialStage s)
{
    return s == TriaxialStage::Compression ? "isotropic compression" : s == TriaxialStage::Shear ? "triaxial shear" : "done";
}

/// "compression", "shear", "done" (Progress::stage).
constexpr const char* stageWord(TriaxialStage s)
{
    return s == TriaxialStage::Compression ? "compression" : s == TriaxialStage::Shear ? "shear" : "done";
}

}  // namespace lsgrain
