// FireyFlow: Firey's abrasion law (section 3.1) as Gaussian-curvature flow of a narrow-band
// level set, phi_t = b K^ |grad phi| (Eq. 3 in geometric form), K^ = K where K > 0 and H > 0,
// else 0 (Eq. 4-6): only convex points abrade. Explicit Euler; every step
// dt = cfl dx^2 / (b max(w kappa)), kappa = k1 + k2 near the surface (docs/abrasion.md).
// Every active voxel moves with the curvature of the zero surface at the foot of its normal
// (speed extension: offsets keep their spacing), scaled by a smooth cutoff w(|phi|): 1 up to
// `plateauVoxels`, 0 from `cutoffVoxels`. TBB over leaf nodes, double-buffered (speeds from the
// whole field first, then the update); redistancing and band rebuild (redistanceBand) at least
// every `redistanceEvery` steps and whenever the surface moved `redistanceVoxels` somewhere.
// Volume (hence mass loss) is the Appendix integral (levelset/grid_mass.h), kept up to date in
// the update pass. Units: b in m^3/s (arbitrary: only shape against mass loss matters), time in
// s, lengths in m. Deterministic: results do not depend on the thread count.
#pragma once
#include "lsgrain/progress.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <openvdb/openvdb.h>

namespace lsgrain {

struct FireyOptions {
    double b = 1.0;              ///< Firey rate constant, m^3/s
    double cfl = 0.4;            ///< fraction of dx^2/(b kappa); the linear stability limit is 0.5
    double redistanceVoxels = 0.5;  ///< redistance once the surface has moved this far (voxels) somewhere
    int redistanceEvery = 15;    ///< and at least every this many steps (docs/abrasion.md)
    double plateauVoxels = 4.0;  ///< full speed for |phi| <= this
    double cutoffVoxels = 5.0;   ///< zero speed for |phi| >= this (at most the band half-width)
    double epsilonVoxels = 1.5;  ///< Heaviside half-width of the mass integral
    bool openVdbTracker = false; ///< redistance with tools::LevelSetTracker::track() (same scheme, ~3x slower)
    bool extendSpeed = true;     ///< speed of each voxel from the zero surface's curvature at the foot of its normal
};

/// Throws lsgrain::Error naming the bad option.
void validate(const FireyOptions& options);

class FireyFlow {
public:
    /// Deep-copies `initial` (a level set, uniform voxels, half-width > cutoffVoxels + 1).
    explicit FireyFlow(const openvdb::FloatGrid& initial, const FireyOptions& options = {});
    ~FireyFlow();
    FireyFlow(const FireyFlow&) = delete;
    FireyFlow& operator=(const FireyFlow&) = delete;

    /// One explicit step of at most maxDt seconds (> 0; NaN refused); returns the dt taken.
    double step(double maxDt = std::numeric_limits<double>::infinity());
    /// Advance until the mass loss reaches `fraction` (0..1) within `tolerance` (absolute, in
    /// (0, 0.1)), by shortening the last step; a target below the present mass loss is refused. Every step reports progress ("abrasion", done of total in
    /// "% mass loss") and polls callbacks.stop: a stop throws Interrupted, the flow stays at its
    /// last whole step.
    void advanceTo(double fraction, double tolerance = 1e-4, const Callbacks& callbacks = {});
    /// Redistance and rebuild the band now.
    void redistance();

    double volume() const;         ///< m^3, Appendix integral of the current field
    double initialVolume() const;  ///< m^3
    double massLoss() const;       ///< 1 - V/V0
    double time() const;           ///< s
    std::int64_t steps() const;
    std::int64_t redistancings() const;
    std::uint64_t voxelUpdates() const;  ///< active-voxel updates so far
    const FireyOptions& options() const;

    const openvdb::FloatGrid& grid() const;   ///< current state (changes with step())
    openvdb::FloatGrid::Ptr snapshot() const; ///< deep copy of the current state

private:
    struct Impl;
    std::unique_ptr<Impl> m_;
};

}  // namespace lsgrain
