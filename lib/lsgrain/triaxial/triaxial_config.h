// TriaxialConfig: everything a triaxial test needs, read from a TOML file by readTriaxialConfig.
// Unknown keys, out-of-range values and values the run would not use are errors naming the file and key.
// Units: SI (m, s, kg, Pa, N/m); see docs/triaxial.md and docs/examples/*.toml.
#pragma once
#include "lsgrain/breakage/breakage_criterion.h"
#include "lsgrain/defaults.h"
#include "lsgrain/dem/contact_law.h"

#include <string>
#include <vector>

namespace lsgrain {

/// The most bodies a config may ask for (`count`, or shapes x `copies`), 66x the paper's 15,000;
/// the memory a run needs is estimated and checked separately (docs/triaxial.md "Checks").
constexpr int kMaxTriaxialBodies = 1000000;

/// What holds the specimen: six servo walls (the paper's box) or a periodic cell (no walls; the
/// bulk without a boundary layer, dem/periodic_cell.h).
enum class TriaxialBoundary { Walls, Periodic };

struct TriaxialConfig {
    std::string path;                ///< the file it was read from ("" when built in code); names it in resume errors
    // [shapes]
    std::vector<std::string> files;  ///< meshes (STL/OBJ/PLY/OFF) or .vdb level sets, or folders of them (relative to the
                                     ///< config; a folder gives only its .vdb files when `grid` is set)
    std::string grid;                ///< grid name to take from .vdb files ("" = the first level set)
    int copies = 1;                  ///< bodies per shape (or `count` in total, cycling through the shapes)
    int count = 0;                   ///< 0 = shapes x copies; else 1..kMaxTriaxialBodies
    double scale = 1;                ///< size factor applied to every shape
    std::string shapeSet;            ///< shapes.set: a shape-set file (triaxial/shape_set.h) giving files and scales ("" = files)
    std::vector<double> fileScales;  ///< with shapes.set: each file's size factor (scale is then 1)
    double density = kDefaultDensity; ///< kg/m^3
    int nodes = 2000;                ///< surface nodes per shape
    int resolution = 50;             ///< voxels per D_eq when a mesh is converted
    std::string units = "m";         ///< mesh units: m, cm, mm
    // [contact]
    LinearLawParams law;             ///< mode, kn, ks, kn_area, ks_area, damping_ratio / restitution
    double friction = 0.5;           ///< mu_p during shear (0 during compression)
    double wallFriction = 0;         ///< mu_pw during shear (0 during compression)
    // [specimen]
    double solidFraction = 0.1;      ///< of the initial loose packing (sets the box)
    unsigned seed = 1;
    // [boundary]
    TriaxialBoundary boundary = TriaxialBoundary::Walls;  ///< kind = "walls" | "periodic"
    bool periodic() const { return boundary == TriaxialBoundary::Periodic; }
    // [isotropic]
    double confining = 1e5;          ///< sigma_0, Pa
    double stressTolerance = 0.01;   ///< |sigma_ii / sigma_0 - 1| at the end of compression
    double kineticRatio = 1e-10;     ///< stop when E_k < ratio * kn * D50^2 per particle
    long maxCompressionSteps = 2000000;
    // [shear]
    double strainRate = 0.01;        ///< 1/s, axial (top wall)
    double axialStrain = 0.55;       ///< stop at this epsilon_1
    // [servo]
    double servoAlpha = 0.05;        ///< fraction of the force error closed per step
    double servoMaxSpeed = 0.05;     ///< m/s
    // [integration]
    double timeStepFactor = 0.2;     ///< dt = f sqrt(m_min / k_min)
    double localDamping = 0.2;       ///< Cundall alpha
    double densityScaling = 1;       ///< multiplies every mass (quasi-static speed-up; checked by the inertial number)
    // [output]
    long outputEvery = 1000;         ///< steps between CSV rows
    long vtkEvery = 0;               ///< steps between VTK snapshots (0 = start and end of each stage; also with every contact snapshot)
    long checkpointEvery = 20000;    ///< steps between checkpoints
    long contactsEvery = 0;          ///< steps between contact snapshots (0 = with each VTK snapshot)
    // [breakage] (optional; off unless enabled)
    bool breakage = false;           ///< grains break during the run (breakage/grain_breakage.h)
    BreakageOptions breakageOptions; ///< strength, reference_diameter, weibull_modulus, seed, min_fragment_diameter, check_every
    /// Tables absent from the file, taken whole from their defaults (readTriaxialConfig fills it;
    /// a run names them in one warning line).
    std::vector<std::string> defaultedSections;
};

/// A table of the config and the keys it accepts.
struct TriaxialConfigSection {
    std::string name;
    std::vector<std::string> keys;
};

/// Every key a triaxial config accepts, table by table: the parser's own list (any other key is
/// refused as unknown), in the order the effective config writes them.
const std::vector<TriaxialConfigSection>& triaxialConfigKeys();

/// Throws lsgrain::Error "FILE: key: problem" for a missing file, a folder, bad TOML, an unknown key or a bad value,
/// and for a value the run would not use: both of shapes.copies and shapes.count, of contact.restitution
/// and contact.damping_ratio, a key of another contact mode, shapes.grid without a .vdb file,
/// shapes.units or shapes.resolution without a mesh, contact.wall_friction in a periodic cell
/// (docs/triaxial.md "Checks").
/// `extraTables`: top-level tables a caller parses itself (the study's [study]), not refused as unknown.
TriaxialConfig readTriaxialConfig(const std::string& path, const std::vector<std::string>& extraTables = {});

/// The same from TOML text; `name` stands for the file in messages, and relative paths in
/// shapes.files resolve against its folder ("" or a bare name: the working directory).
TriaxialConfig readTriaxialConfigText(const std::string& text, const std::string& name,
                                      const std::vector<std::string>& extraTables = {});

}  // namespace lsgrain
