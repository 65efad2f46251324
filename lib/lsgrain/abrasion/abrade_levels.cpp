#include "lsgrain/abrasion/abrade_levels.h"

#include "lsgrain/error.h"
#include "lsgrain/levelset/grid_mass.h"

#include <cmath>
#include <cstdio>

namespace lsgrain {

void validateLevels(const std::vector<double>& levels)
{
    if (levels.empty()) throw Error("no mass-loss level given");
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (!(levels[i] > 0.0 && levels[i] < 100.0))
            throw Error("mass-loss level " + num(levels[i]) + " % is outside (0, 100)");
        if (i > 0 && !(levels[i] > levels[i - 1]))
            throw Error("mass-loss levels must increase strictly (got " + num(levels[i - 1]) + " then " +
                        num(levels[i]) + ")");
        // Grids and files are named at 0.1 % (A05.0): two levels, or a level and the fresh A00.0,
        // must not share a name.
        const std::string name = levelName(levels[i]);
        if (name == levelName(0.0))
            throw Error("mass-loss level " + num(levels[i]) + " % is named " + name +
                        " like the fresh particle: levels are named to 0.1 %");
        if (i > 0 && name == levelName(levels[i - 1]))
            throw Error("mass-loss levels " + num(levels[i - 1]) + " and " + num(levels[i]) + " % are both named " + name +
                        ": levels are named to 0.1 %");
    }
}

std::string levelName(double pct)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "A%04.1f", pct);
    return buf;
}

namespace {

openvdb::FloatGrid::Ptr tagged(openvdb::FloatGrid::Ptr g, const openvdb::FloatGrid& input, double target, double loss,
                               double time, std::int64_t steps, double b)
{
    for (auto it = input.beginMeta(); it != input.endMeta(); ++it) g->insertMeta(it->first, *it->second);
    g->setName(levelName(target));
    g->insertMeta("lsgrain_particle", openvdb::StringMetadata(input.getName()));
    g->insertMeta("lsgrain_target_pct", openvdb::DoubleMetadata(target));
    g->insertMeta("lsgrain_mass_loss_pct", openvdb::DoubleMetadata(loss));
    // The Firey model time (b sets its scale: not a physical time, docs/abrasion.md).
    g->insertMeta("lsgrain_model_time_s", openvdb::DoubleMetadata(time));
    // The level's own D_eq: the fresh one scaled by the measured volume ratio (1 - A)^(1/3).
    if (auto d = input.getMetadata<openvdb::DoubleMetadata>("lsgrain_deq_m"))
        g->insertMeta("lsgrain_deq_m", openvdb::DoubleMetadata(d->value() * std::cbrt(1.0 - loss / 100.0)));
    g->insertMeta("lsgrain_steps", openvdb::Int64Metadata(steps));
    g->insertMeta("lsgrain_b_m3_per_s", openvdb::DoubleMetadata(b));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    return g;
}

}  // namespace

std::vector<AbrasionLevel> abradeToLevels(const openvdb::FloatGrid& initial, const AbrasionOptions& options,
                                          const Callbacks& cb)
{
    validateLevels(options.levelsPct);
    if (!(options.tolerancePct > 0.0 && options.tolerancePct <= 0.05))
        throw Error("landing tolerance must lie in (0, 0.05] %");
    const double V0 = massProperties(initial, 1.0, options.flow.epsilonVoxels).volume;
    FireyFlow flow(initial, options.flow);
    std::vector<AbrasionLevel> out;
    out.push_back({0.0, 0.0, 0.0, 0, tagged(initial.deepCopy(), initial, 0.0, 0.0, 0.0, 0, options.flow.b)});
    Callbacks perStep = cb;  // the flow's own report, against the last level
    const double last = options.levelsPct.back();
    if (cb.progress)
        perStep.progress = [&](const Progress& p) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "abrasion %.2f %% of %.4g %% mass loss, step %lld", p.done, last, (long long)flow.steps());
            cb.report({p.stage, p.item, p.done, last, p.unit, -1, buf});
        };
    for (double pct : options.levelsPct) {
        // Land, redistance (the stored field is a distance field), re-measure with the Appendix
        // integral; redistancing moves the volume by ~1e-4, so land again if that left us short.
        double loss = 0.0;
        openvdb::FloatGrid::Ptr g;
        for (int round = 0; round < 4; ++round) {
            flow.advanceTo(pct / 100.0, options.tolerancePct / 100.0, perStep);
            flow.redistance();
            g = flow.snapshot();
            loss = 100.0 * (1.0 - massProperties(*g, 1.0, options.flow.epsilonVoxels).volume / V0);
            if (loss >= pct - options.tolerancePct) break;
        }
        out.push_back({pct, loss, flow.time(), flow.steps(),
                       tagged(g, initial, pct, loss, flow.time(), flow.steps(), options.flow.b), flow.voxelUpdates(),
                       flow.redistancings()});
    }
    return out;
}

}  // namespace lsgrain
