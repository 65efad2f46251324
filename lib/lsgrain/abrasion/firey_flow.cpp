#include "lsgrain/abrasion/firey_flow.h"

#include "lsgrain/abrasion/curvature_kernel.h"
#include "lsgrain/error.h"
#include "lsgrain/levelset/heaviside.h"

#include <algorithm>
#include <array>
#include <map>
#include <openvdb/tools/LevelSetTracker.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <vector>

namespace lsgrain {
namespace {

using Tree = openvdb::FloatTree;
using Leaf = Tree::LeafNodeType;
constexpr int P = 10;                 // padded block edge: 8 + 1 each side
constexpr int SX = P * P, SY = P;     // strides (z fastest, as in OpenVDB leaves)

constexpr std::size_t kNone = ~std::size_t(0);

/// The 18 face and edge neighbours of a leaf: their leaf index, or kNone and the tile value there.
struct Neighbours {
    std::array<std::size_t, 18> index;
    std::array<float, 18> value;
};
const std::array<openvdb::Coord, 18> kOffsets = [] {
    std::array<openvdb::Coord, 18> o{};
    int n = 0;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z) {
                const int nz = (x != 0) + (y != 0) + (z != 0);
                if (nz == 1 || nz == 2) o[n++] = openvdb::Coord(x, y, z);
            }
    return o;
}();

/// Jiang-Peng HJ-WENO5 combination of five one-sided differences.
inline double weno5(double v1, double v2, double v3, double v4, double v5)
{
    const double p1 = v1 / 3 - 7 * v2 / 6 + 11 * v3 / 6, p2 = -v2 / 6 + 5 * v3 / 6 + v4 / 3,
                 p3 = v3 / 3 + 5 * v4 / 6 - v5 / 6;
    const double s1 = 13.0 / 12 * (v1 - 2 * v2 + v3) * (v1 - 2 * v2 + v3) + 0.25 * (v1 - 4 * v2 + 3 * v3) * (v1 - 4 * v2 + 3 * v3);
    const double s2 = 13.0 / 12 * (v2 - 2 * v3 + v4) * (v2 - 2 * v3 + v4) + 0.25 * (v2 - v4) * (v2 - v4);
    const double s3 = 13.0 / 12 * (v3 - 2 * v4 + v5) * (v3 - 2 * v4 + v5) + 0.25 * (3 * v3 - 4 * v4 + v5) * (3 * v3 - 4 * v4 + v5);
    const double e = 1e-6 * std::max({v1 * v1, v2 * v2, v3 * v3, v4 * v4, v5 * v5}) + 1e-99;
    const double a1 = 0.1 / ((s1 + e) * (s1 + e)), a2 = 0.6 / ((s2 + e) * (s2 + e)), a3 = 0.3 / ((s3 + e) * (s3 + e));
    return (a1 * p1 + a2 * p2 + a3 * p3) / (a1 + a2 + a3);
}

constexpr int Q = 14;                  // block with 3 layers of face neighbours (WENO5 reach)
constexpr int QX = Q * Q, QY = Q;

inline double cutoff(double a, double beta, double gamma)
{
    if (a <= beta) return 1.0;
    if (a >= gamma) return 0.0;
    const double t = (gamma - a) / (gamma - beta);
    return t * t * (3.0 - 2.0 * t);
}

}  // namespace

void validate(const FireyOptions& o)
{
    if (!(o.b > 0.0 && std::isfinite(o.b))) throw Error("Firey rate b must be positive");
    if (!(o.cfl > 0.0 && o.cfl <= 0.5)) throw Error("CFL factor must lie in (0, 0.5]");
    if (o.redistanceEvery < 1) throw Error("redistance interval must be at least 1 step");
    if (o.rebuildEvery < 0 || (o.rebuildEvery > 0 && o.rebuildEvery % o.redistanceEvery != 0))
        throw Error("band rebuild interval must be 0 or a multiple of the redistance interval");
    if (!(o.plateauVoxels >= o.epsilonVoxels + 1.0 && o.cutoffVoxels > o.plateauVoxels))
        throw Error("speed cutoff must satisfy eps + 1 <= plateau < cutoff (voxels)");
}

struct FireyFlow::Impl {
    FireyOptions opt;
    openvdb::FloatGrid::Ptr grid;
    double dx = 0, V0 = 0, interior = 0, band = 0, t = 0;
    std::int64_t nSteps = 0, nRedist = 0;
    std::uint64_t updates = 0, nActive = 0;
    MassWeight weight{1, 1.5, true};
    std::unique_ptr<openvdb::tree::LeafManager<Tree>> leaves;
    std::vector<Neighbours> nbr;
    std::vector<float> speed;   // per leaf, 512 values (m/s), 0 where inactive
    std::vector<float> invGrad; // per leaf, 1/|grad phi| (distance = phi * invGrad, first order)
    std::vector<float> dtLimit; // per leaf, own stable dt of voxels outside the CFL band (inf inside)
    std::vector<double> sums;   // per leaf weight sums
    std::vector<float> work[2], pin;  // redistancing buffers; pinned interface values (NaN: free)

    /// Rebuild everything derived from the band topology (after construction and redistancing).
    void rebuild()
    {
        leaves = std::make_unique<openvdb::tree::LeafManager<Tree>>(grid->tree());
        const std::size_t n = leaves->leafCount();
        nbr.resize(n);
        std::map<openvdb::Coord, std::size_t> index;
        for (std::size_t i = 0; i < n; ++i) index.emplace(leaves->leaf(i).origin(), i);
        speed.assign(n * Leaf::SIZE, 0.0f);
        invGrad.assign(n * Leaf::SIZE, 1.0f);
        dtLimit.assign(n * Leaf::SIZE, std::numeric_limits<float>::infinity());
        sums.assign(n, 0.0);
        const Tree& tree = grid->tree();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            openvdb::tree::ValueAccessor<const Tree> acc(tree);
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const openvdb::Coord o = leaves->leaf(i).origin();
                for (int k = 0; k < 18; ++k) {
                    const openvdb::Coord c = o + openvdb::Coord(kOffsets[k].x() * 8, kOffsets[k].y() * 8, kOffsets[k].z() * 8);
                    const auto f = index.find(c);
                    nbr[i].index[k] = f != index.end() ? f->second : kNone;
                    nbr[i].value[k] = f != index.end() ? 0.0f : acc.getValue(c);
                }
            }
        });
        // Weight of everything that does not move: inactive leaf voxels and tiles (exactly 0 or 1).
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                double s = 0.0;
                for (auto it = leaves->leaf(i).cbeginValueOff(); it; ++it) s += weight(*it);
                sums[i] = s;
            }
        });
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

    /// Fill a 10^3 block with phi/dx of leaf i and the faces/edges of its neighbours.
    void gather(std::size_t i, float* blk) const
    {
        const float s = float(1.0 / dx);
        const float* self = leaves->leaf(i).buffer().data();
        for (int x = 0; x < 8; ++x)
            for (int y = 0; y < 8; ++y)
                for (int z = 0; z < 8; ++z) blk[(x + 1) * SX + (y + 1) * SY + z + 1] = s * self[(x << 6) | (y << 3) | z];
        const Neighbours& nb = nbr[i];
        for (int k = 0; k < 18; ++k) {
            const openvdb::Coord d = kOffsets[k];
            // Block range along each axis: -1 -> index 0 (neighbour's 7), 0 -> 1..8, +1 -> 9 (neighbour's 0).
            int lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = d[a] < 0 ? 0 : d[a] > 0 ? 9 : 1;
                hi[a] = d[a] < 0 ? 0 : d[a] > 0 ? 9 : 8;
            }
            const float* src = nb.index[k] != kNone ? leaves->leaf(nb.index[k]).buffer().data() : nullptr;
            for (int x = lo[0]; x <= hi[0]; ++x)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    for (int z = lo[2]; z <= hi[2]; ++z) {
                        float v = nb.value[k];
                        if (src) v = src[(((x + 7) & 7) << 6) | (((y + 7) & 7) << 3) | ((z + 7) & 7)];
                        blk[x * SX + y * SY + z] = s * v;
                    }
        }
    }

    /// Pass 1: speeds of every active voxel from the current field; returns max(w kappa), 1/m.
    double computeSpeeds()
    {
        const double b = opt.b, beta = opt.plateauVoxels, gamma = opt.cutoffVoxels;
        const double invDx = 1.0 / dx, invDx2 = invDx * invDx;
        const double cflBand = opt.epsilonVoxels + 1.0;  // the mass integral's support
        return tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, leaves->leafCount()), 0.0,
            [&](const auto& r, double kmax) {
                float blk[P * P * P];
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    gather(i, blk);
                    const Leaf& leaf = leaves->leaf(i);
                    float* sp = &speed[i * Leaf::SIZE];
                    float* ig = &invGrad[i * Leaf::SIZE];
                    float* dtl = &dtLimit[i * Leaf::SIZE];
                    for (auto it = leaf.cbeginValueOn(); it; ++it) {
                        const openvdb::Index n = it.pos();
                        const int x = n >> 6, y = (n >> 3) & 7, z = n & 7;
                        const float* p = blk + (x + 1) * SX + (y + 1) * SY + z + 1;
                        const Curvature c = curvatureAt(p, SX, SY);
                        ig[n] = c.normGrad > 0.1 ? float(1.0 / c.normGrad) : 1.0f;
                        const double w = cutoff(std::abs(double(*p)) * ig[n], beta, gamma);
                        double v = 0.0;
                        float lim = std::numeric_limits<float>::infinity();
                        if (w > 0.0 && c.gauss > 0.0 && c.kappa > 0.0) {  // Eq. 6: convex points only
                            v = b * c.gauss * invDx2 * w * c.normGrad;
                            const double k = w * c.kappa * invDx;
                            // The step is set by the surface region; voxels farther out that are
                            // stiffer (sharp inner offsets, medial axis) take their own stable dt.
                            if (std::abs(double(*p)) * ig[n] <= cflBand) kmax = std::max(kmax, k);
                            else lim = float(opt.cfl * dx * dx / (b * k));
                        }
                        sp[n] = float(v);
                        dtl[n] = lim;
                    }
                }
                return kmax;
            },
            [](double a, double c) { return std::max(a, c); });
    }

    /// Weight sum of the active voxels after phi += dt * speed (written when `write`).
    double bandSum(double dt, bool write = false)
    {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves->leafCount()), [&](const auto& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                Leaf& leaf = leaves->leaf(i);
                float* phi = leaf.buffer().data();
                const float* sp = &speed[i * Leaf::SIZE];
                const float* ig = &invGrad[i * Leaf::SIZE];
                const float* dtl = &dtLimit[i * Leaf::SIZE];
                double s = 0.0;
                for (auto it = leaf.cbeginValueOn(); it; ++it) {
                    const openvdb::Index n = it.pos();
                    const float v = phi[n] + std::min(float(dt), dtl[n]) * sp[n];
                    if (write) phi[n] = v;
                    s += weight(double(v) * ig[n]);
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

    /// phi/dx of leaf i and 3 layers of its 6 face neighbours in a 14^3 block (edges unused).
    void gatherWide(std::size_t i, const std::vector<float>& src, float* blk) const
    {
        const float s = float(1.0 / dx);
        const float* self = &src[i * Leaf::SIZE];
        for (int x = 0; x < 8; ++x)
            for (int y = 0; y < 8; ++y)
                for (int z = 0; z < 8; ++z) blk[(x + 3) * QX + (y + 3) * QY + z + 3] = s * self[(x << 6) | (y << 3) | z];
        for (int k = 0; k < 18; ++k) {
            const openvdb::Coord d = kOffsets[k];
            if (std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z()) != 1) continue;
            const std::size_t j = nbr[i].index[k];
            const float* data = j != kNone ? &src[j * Leaf::SIZE] : nullptr;
            int lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = d[a] < 0 ? 0 : d[a] > 0 ? 11 : 3;
                hi[a] = d[a] < 0 ? 2 : d[a] > 0 ? 13 : 10;
            }
            for (int x = lo[0]; x <= hi[0]; ++x)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    for (int z = lo[2]; z <= hi[2]; ++z) {
                        float v = nbr[i].value[k];
                        if (data) v = data[(((x + 5) & 7) << 6) | (((y + 5) & 7) << 3) | ((z + 5) & 7)];
                        blk[x * QX + y * QY + z] = s * v;
                    }
        }
    }

    /// Our redistancing on the fixed band: interface voxels (a face neighbour of the other sign)
    /// pinned to phi0/|grad phi0|, the others `iters` Euler steps (0.3 voxel) of
    /// phi_tau = sign(phi0)(1 - |grad phi|), Godunov upwinding of HJ-WENO5 one-sided differences.
    void reinitialize(int iters)
    {
        const std::size_t n = leaves->leafCount();
        std::vector<float>& cur = work[0];
        std::vector<float>& nxt = work[1];
        cur.resize(n * Leaf::SIZE);
        nxt.resize(n * Leaf::SIZE);
        for (std::size_t i = 0; i < n; ++i) std::copy_n(leaves->leaf(i).buffer().data(), Leaf::SIZE, &cur[i * Leaf::SIZE]);
        // Once: interface voxels of phi0 and their pinned values (NaN for the free voxels).
        pin.assign(n * Leaf::SIZE, std::numeric_limits<float>::quiet_NaN());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            float blk0[P * P * P];
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                gather(i, blk0);  // phi0: the leaf buffers are not touched until the end
                for (auto v = leaves->leaf(i).cbeginValueOn(); v; ++v) {
                    const openvdb::Index m = v.pos();
                    const float* p0 = blk0 + ((m >> 6) + 1) * SX + (((m >> 3) & 7) + 1) * SY + (m & 7) + 1;
                    const bool in = p0[0] < 0;
                    if ((p0[SX] < 0) == in && (p0[-SX] < 0) == in && (p0[SY] < 0) == in && (p0[-SY] < 0) == in &&
                        (p0[1] < 0) == in && (p0[-1] < 0) == in)
                        continue;
                    const double gx = 0.5 * (double(p0[SX]) - p0[-SX]), gy = 0.5 * (double(p0[SY]) - p0[-SY]),
                                 gz = 0.5 * (double(p0[1]) - p0[-1]);
                    pin[i * Leaf::SIZE + m] = float(dx * p0[0] / std::sqrt(std::max(gx * gx + gy * gy + gz * gz, 1e-4)));
                }
            }
        });
        const float bg = grid->background();
        for (int it = 0; it < iters; ++it) {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
                float blk[Q * Q * Q];
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    gatherWide(i, cur, blk);
                    const Leaf& leaf = leaves->leaf(i);
                    const float* phi0 = leaf.buffer().data();
                    const float* pinned = &pin[i * Leaf::SIZE];
                    float* out = &nxt[i * Leaf::SIZE];
                    std::copy_n(&cur[i * Leaf::SIZE], Leaf::SIZE, out);
                    for (auto v = leaf.cbeginValueOn(); v; ++v) {
                        const openvdb::Index m = v.pos();
                        if (!std::isnan(pinned[m])) {
                            out[m] = pinned[m];
                            continue;
                        }
                        const bool in = phi0[m] < 0;
                        const float* q = blk + ((m >> 6) + 3) * QX + (((m >> 3) & 7) + 3) * QY + (m & 7) + 3;
                        double g2 = 0.0;
                        for (int st : {QX, QY, 1}) {
                            double d[6];  // d[k] = q[k-2] - q[k-3] along the axis, k = 0..5
                            for (int k = 0; k < 6; ++k) d[k] = double(q[(k - 2) * st]) - q[(k - 3) * st];
                            const double a = weno5(d[0], d[1], d[2], d[3], d[4]);  // backward
                            const double b = weno5(d[5], d[4], d[3], d[2], d[1]);  // forward
                            g2 += in ? std::max(std::min(a, 0.0) * std::min(a, 0.0), std::max(b, 0.0) * std::max(b, 0.0))
                                     : std::max(std::max(a, 0.0) * std::max(a, 0.0), std::min(b, 0.0) * std::min(b, 0.0));
                        }
                        const double val = double(q[0]) - 0.3 * (in ? -1.0 : 1.0) * (std::sqrt(g2) - 1.0);
                        out[m] = float(std::max(-double(bg), std::min(double(bg), val * dx)));
                    }
                }
            });
            std::swap(cur, nxt);
        }
        for (std::size_t i = 0; i < n; ++i) {
            Leaf& leaf = leaves->leaf(i);
            for (auto v = leaf.cbeginValueOn(); v; ++v) leaf.buffer().data()[v.pos()] = cur[i * Leaf::SIZE + v.pos()];
        }
        ++nRedist;
        computeSpeeds();
        band = bandSum(0.0);
    }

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
        updates += nActive;
        if (nSteps % opt.redistanceEvery != 0) return;
        if (opt.rebuildEvery > 0 && nSteps % opt.rebuildEvery != 0) reinitialize(3);
        else track();
    }

    void track()
    {
        openvdb::tools::LevelSetTracker<openvdb::FloatGrid> tracker(*grid);
        tracker.track();
        ++nRedist;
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
    if (m_->grid->background() < (options.cutoffVoxels + 1.0) * m_->dx * 0.999)
        throw Error("grid '" + initial.getName() + "': narrow band too thin for the flow (half-width must exceed cutoff + 1 voxel)");
    m_->weight = MassWeight(m_->dx, options.epsilonVoxels, true);
    m_->rebuild();
    m_->V0 = m_->volumeNow();
    if (!(m_->V0 > 0)) throw Error("grid '" + initial.getName() + "' encloses no volume");
}

FireyFlow::~FireyFlow() = default;

double FireyFlow::step(double maxDt)
{
    Impl& m = *m_;
    const double dt = std::min(maxDt, m.stableDt());
    m.commit(dt);
    return dt;
}

void FireyFlow::advanceTo(double fraction, double tolerance, const std::function<bool()>& keepGoing)
{
    Impl& m = *m_;
    if (!(fraction > 0.0 && fraction < 1.0)) throw Error("mass-loss target must lie in (0, 1)");
    double rate = 0.0;  // d(loss)/dt of the last step, to see the target coming
    while (massLoss() < fraction - tolerance) {
        if (keepGoing && !keepGoing()) throw Error("interrupted");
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
