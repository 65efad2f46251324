#include "lsgrain/abrasion/firey_flow.h"

#include "lsgrain/abrasion/band_redistance.h"
#include "lsgrain/abrasion/flow_speed.h"
#include "lsgrain/abrasion/leaf_blocks.h"
#include "lsgrain/error.h"
#include "lsgrain/levelset/heaviside.h"

#include <algorithm>
#include <cstdio>
#include <openvdb/tools/LevelSetTracker.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <utility>
#include <vector>

namespace lsgrain {

void validate(const FireyOptions& o)
{
    if (!(o.b > 0.0 && std::isfinite(o.b))) throw Error("Firey rate b must be positive");
    if (!(o.cfl > 0.0 && o.cfl <= 0.5)) throw Error("CFL factor must lie in (0, 0.5]");
    if (!(o.redistanceVoxels > 0.0 && o.redistanceVoxels <= o.plateauVoxels - o.epsilonVoxels - 1.0 + 1e-12))
        throw Error("redistance distance must lie in (0, plateau - eps - 1] voxels");
    if (o.redistanceEvery < 1) throw Error("redistance interval must be at least 1 step");
    if (!(o.plateauVoxels >= o.epsilonVoxels + 1.0 && o.cutoffVoxels > o.plateauVoxels))
        throw Error("speed cutoff must satisfy eps + 1 <= plateau < cutoff (voxels)");
}

struct FireyFlow::Impl {
    using Tree = openvdb::FloatTree;
    using Leaf = Tree::LeafNodeType;

    FireyOptions opt;
    openvdb::FloatGrid::Ptr grid;
    double dx = 0, V0 = 0, interior = 0, band = 0, t = 0;
    double vmax = 0, moved = 0;  // largest surface speed (m/s); distance moved since redistancing (m)
    std::int64_t nSteps = 0, nRedist = 0, sinceRedist = 0;
    std::uint64_t updates = 0, nActive = 0;
    MassWeight weight{1, 1.5, true};
    MassWeightTable bandWeight{1.5, true};  // the same weight in voxel units, for the band sums
    std::unique_ptr<openvdb::tree::LeafManager<Tree>> leaves;
    std::unique_ptr<LeafBlocks> blocks;
    std::vector<float> speed;   // per leaf, 512 values (m/s), 0 where it does not move
    std::vector<float> invGrad; // per leaf, 1/|grad phi| (distance = phi * invGrad, first order)
    std::vector<float> dtLimit; // per leaf, own stable dt of voxels outside the CFL band (inf inside)
    std::vector<double> sums;   // per leaf weight sums
    RedistanceWorkspace redistanceWork;

    /// Rebuild everything derived from the band topology (after construction and redistancing).
    void rebuild()
    {
        blocks.reset();
        leaves = std::make_unique<openvdb::tree::LeafManager<Tree>>(grid->tree());
        blocks = std::make_unique<LeafBlocks>(*leaves);
        const std::size_t n = leaves->leafCount();
        speed.resize(n * Leaf::SIZE);  // all written by computeSpeeds below
        invGrad.resize(n * Leaf::SIZE);
        dtLimit.resize(n * Leaf::SIZE);
        sums.resize(n);
        // Weight of everything that does not move: inactive leaf voxels and tiles (exactly 0 or 1).
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                double s = 0.0;
                for (auto it = leaves->leaf(i).cbeginValueOff(); it; ++it) s += weight(*it);
                sums[i] = s;
            }
        });
        const Tree& tree = grid->tree();
        double in = 0;
        for (double s : sums) in += s;  // fixed order: deterministic
        auto tile = tree.cbeginValueOff();
        tile.setMaxDepth(tree.treeDepth() - 2);  // tiles only, not leaf voxels
        for (; tile; ++tile) in += weight(*tile) * double(tile.getVoxelCount());
        interior = in;
        nActive = tree.activeVoxelCount();
        computeSpeeds();  // fills invGrad for the volume estimate
        band = bandSum(0.0);
    }

    /// Speeds of every active voxel from the current field (and vmax); returns max(w kappa), 1/m.
    double computeSpeeds()
    {
        using Pair = std::pair<float, float>;  // (max w kappa, max speed)
        const FlowSpeedParams q{float(opt.b / (dx * dx)), float(opt.cfl * dx * dx / opt.b), float(1.0 / dx),
                                float(opt.plateauVoxels), float(opt.cutoffVoxels),
                                float(opt.epsilonVoxels + 1.0),  // the mass integral's support
                                opt.extendSpeed};
        const Pair m = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, leaves->leafCount()), Pair(0.0f, 0.0f),
            [&](const auto& r, Pair km) {
                float blk[LeafBlocks::P * LeafBlocks::P * LeafBlocks::P];
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    blocks->gather(i, q.invDx, blk);
                    const std::size_t o = i * Leaf::SIZE;
                    std::uint64_t mask[8];
                    for (int w = 0; w < 8; ++w) mask[w] = leaves->leaf(i).getValueMask().getWord<std::uint64_t>(w);
                    km.first = std::max(km.first, flowSpeeds(blk, mask, q, &speed[o], &invGrad[o], &dtLimit[o], km.second));
                }
                return km;
            },
            [](Pair a, Pair c) { return Pair(std::max(a.first, c.first), std::max(a.second, c.second)); });
        vmax = m.second;  // max is exact in any order: deterministic
        return m.first;
    }

    /// Weight sum of the active voxels after phi += dt * speed (written when `write`). Inactive
    /// voxels have speed 0, so the update runs over whole leaves; only active voxels within the
    /// weight's reach need the table, the others weigh exactly 1 (inside) or 0.
    double bandSum(double dt, bool write = false)
    {
        const float invDx = float(1.0 / dx), reach = float(bandWeight.reach());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves->leafCount()), [&](const auto& r) {
            float v[Leaf::SIZE], u[Leaf::SIZE];
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                Leaf& leaf = leaves->leaf(i);
                float* phi = leaf.buffer().data();
                const float* sp = &speed[i * Leaf::SIZE];
                const float* ig = &invGrad[i * Leaf::SIZE];
                const float* dtl = &dtLimit[i * Leaf::SIZE];
                for (int n = 0; n < int(Leaf::SIZE); ++n) {
                    v[n] = phi[n] + std::min(float(dt), dtl[n]) * sp[n];
                    u[n] = v[n] * ig[n] * invDx;
                }
                if (write) std::copy_n(v, Leaf::SIZE, phi);
                double s = 0.0;
                for (auto it = leaf.cbeginValueOn(); it; ++it) {
                    const float x = u[it.pos()];
                    if (x <= -reach) s += 1.0;
                    else if (x < reach) s += bandWeight(double(x));
                }
                sums[i] = s;
            }
        });
        double total = 0.0;
        for (double s : sums) total += s;  // fixed order: deterministic
        return total;
    }

    double volumeOf(double bandWeight) const { return (interior + bandWeight) * dx * dx * dx; }
    double volumeNow() const { return volumeOf(band); }

    /// Speeds of the current field and the CFL step (docs/abrasion.md).
    double stableDt()
    {
        const double kmax = computeSpeeds();
        if (!(kmax > 0.0)) throw Error("no convex point left to abrade");
        return opt.cfl * dx * dx / (opt.b * kmax);
    }

    /// phi += dt * speed (speeds from the last computeSpeeds), bookkeeping, periodic redistancing.
    void commit(double dt)
    {
        band = bandSum(dt, true);
        t += dt;
        ++nSteps;
        ++sinceRedist;
        updates += nActive;
        moved += dt * vmax;
        if (moved >= opt.redistanceVoxels * dx || sinceRedist >= opt.redistanceEvery) track();
    }

    void track()
    {
        if (opt.openVdbTracker) {
            openvdb::tools::LevelSetTracker<openvdb::FloatGrid> tracker(*grid);
            tracker.track();
        } else {
            redistanceBand(*grid, 3, redistanceWork);
        }
        ++nRedist;
        moved = 0;
        sinceRedist = 0;
        rebuild();
    }
};
FireyFlow::FireyFlow(const openvdb::FloatGrid& initial, const FireyOptions& options) : m_(std::make_unique<Impl>())
{
    validate(options);
    if (initial.getGridClass() != openvdb::GRID_LEVEL_SET || !initial.hasUniformVoxels())
        throw Error("grid '" + initial.getName() + "' is not a level set with cubic voxels");
    m_->opt = options;
    m_->grid = initial.deepCopy();
    m_->dx = initial.voxelSize()[0];
    if (m_->grid->background() < options.cutoffVoxels * m_->dx * 0.999)
        throw Error("grid '" + initial.getName() + "': narrow band too thin for the flow (half-width " + num(initial.background() / m_->dx) +
                    " voxels must reach the speed cutoff, " + num(options.cutoffVoxels) + ": widen it with widenBand, levelset/widen_band.h)");
    m_->weight = MassWeight(m_->dx, options.epsilonVoxels, true);
    m_->bandWeight = MassWeightTable(options.epsilonVoxels, true);
    m_->rebuild();
    m_->V0 = m_->volumeNow();
    if (!(m_->V0 > 0)) throw Error("grid '" + initial.getName() + "' encloses no volume");
}

FireyFlow::~FireyFlow() = default;

double FireyFlow::step(double maxDt)
{
    Impl& m = *m_;
    if (!(maxDt > 0.0)) throw Error("step: the largest time step must be positive, s (got " + num(maxDt) + ")");
    const double dt = std::min(maxDt, m.stableDt());
    m.commit(dt);
    return dt;
}

void FireyFlow::advanceTo(double fraction, double tolerance, const Callbacks& cb)
{
    Impl& m = *m_;
    if (!(fraction > 0.0 && fraction < 1.0)) throw Error("mass-loss target " + num(fraction) + " must lie in (0, 1)");
    if (!(tolerance > 0.0 && tolerance < 0.1)) throw Error("mass-loss tolerance " + num(tolerance) + " must lie in (0, 0.1)");
    // A landing may overshoot its level by a few 1e-4 (abradeToLevels asks for each level again):
    // refuse only a target clearly behind the flow.
    if (fraction < massLoss() - std::max(tolerance, 1e-3))
        throw Error("mass-loss target " + num(100.0 * fraction) + " % is below the flow's present " + num(100.0 * massLoss()) +
                    " % (the flow only removes material)");
    double rate = 0.0;  // d(loss)/dt of the last step, to see the target coming
    while (massLoss() < fraction - tolerance) {
        if (cb.stopping()) throw Interrupted("interrupted during the abrasion at " + num(100.0 * massLoss()) + " % mass loss");
        double dt = m.stableDt();
        const double before = massLoss();
        if (rate <= 0.0 || before + 2.0 * rate * dt >= fraction - tolerance) {
            // Near the target: trial sums without writing, shortening the step by secant
            // iteration on the (nearly linear) loss(dt) until it lands within the tolerance.
            double after = 1.0 - m.volumeOf(m.bandSum(dt)) / m.V0;
            for (int k = 0; k < 20 && after > fraction + tolerance; ++k) {
                dt *= (fraction - before) / (after - before);
                after = 1.0 - m.volumeOf(m.bandSum(dt)) / m.V0;
            }
        }
        m.commit(dt);
        rate = (massLoss() - before) / dt;
        if (cb.progress) {
            Progress p{"abrasion", "", 100.0 * massLoss(), 100.0 * fraction, "% mass loss", -1, ""};
            char buf[96];
            std::snprintf(buf, sizeof buf, "abrasion %.2f %% of %.4g %% mass loss, step %lld", p.done, p.total, (long long)steps());
            p.text = buf;
            cb.report(p);
        }
        if (m.volumeNow() < std::pow(8.0 * m.dx, 3.0))
            throw Error("particle shrank below 8 voxels across before reaching the mass-loss level");
    }
}

void FireyFlow::redistance() { m_->track(); }
double FireyFlow::volume() const { return m_->volumeNow(); }
double FireyFlow::initialVolume() const { return m_->V0; }
double FireyFlow::massLoss() const { return 1.0 - m_->volumeNow() / m_->V0; }
double FireyFlow::time() const { return m_->t; }
std::int64_t FireyFlow::steps() const { return m_->nSteps; }
std::int64_t FireyFlow::redistancings() const { return m_->nRedist; }
std::uint64_t FireyFlow::voxelUpdates() const { return m_->updates; }
const FireyOptions& FireyFlow::options() const { return m_->opt; }
const openvdb::FloatGrid& FireyFlow::grid() const { return *m_->grid; }
openvdb::FloatGrid::Ptr FireyFlow::snapshot() const { return m_->grid->deepCopy(); }

}  // namespace lsgrain
