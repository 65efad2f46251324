#include "lsgrain/abrasion/band_redistance.h"

#include "lsgrain/abrasion/leaf_blocks.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <openvdb/tools/Prune.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>
#include <vector>

namespace lsgrain {
namespace {

using Tree = openvdb::FloatTree;
using Leaf = Tree::LeafNodeType;

/// HJ-WENO5 combination of five one-sided differences (voxel units, so eps = 1e-6 is scale-free).
inline float weno5(float v1, float v2, float v3, float v4, float v5)
{
    const float s1 = 13.0f / 12 * (v1 - 2 * v2 + v3) * (v1 - 2 * v2 + v3) + 0.25f * (v1 - 4 * v2 + 3 * v3) * (v1 - 4 * v2 + 3 * v3);
    const float s2 = 13.0f / 12 * (v2 - 2 * v3 + v4) * (v2 - 2 * v3 + v4) + 0.25f * (v2 - v4) * (v2 - v4);
    const float s3 = 13.0f / 12 * (v3 - 2 * v4 + v5) * (v3 - 2 * v4 + v5) + 0.25f * (3 * v3 - 4 * v4 + v5) * (3 * v3 - 4 * v4 + v5);
    const float a1 = 0.1f / ((s1 + 1e-6f) * (s1 + 1e-6f)), a2 = 0.6f / ((s2 + 1e-6f) * (s2 + 1e-6f)),
                a3 = 0.3f / ((s3 + 1e-6f) * (s3 + 1e-6f));
    return (a1 * (2 * v1 - 7 * v2 + 11 * v3) + a2 * (5 * v3 - v2 + 2 * v4) + a3 * (2 * v3 + 5 * v4 - v5)) /
           (6 * (a1 + a2 + a3));
}

/// Godunov |d phi/d axis|^2 at q from HJ-WENO5 one-sided differences along stride ST.
template<int ST>
inline float axisNormSqr(const float* q, bool outside)
{
    const float d0 = q[-2 * ST] - q[-3 * ST], d1 = q[-ST] - q[-2 * ST], d2 = q[0] - q[-ST], d3 = q[ST] - q[0],
                d4 = q[2 * ST] - q[ST], d5 = q[3 * ST] - q[2 * ST];
    const float m = weno5(d0, d1, d2, d3, d4), p = weno5(d5, d4, d3, d2, d1);  // backward, forward
    const float a = outside ? std::max(m, 0.0f) : std::min(m, 0.0f);
    const float b = outside ? std::min(p, 0.0f) : std::max(p, 0.0f);
    return std::max(a * a, b * b);
}

/// One Euler step for the 8 voxels of a z-row (u = phi/dx); `out` gets phi (metres).
inline void normaliseRow(const float* row, float dx, float* out)
{
    for (int z = 0; z < 8; ++z) {
        const float* q = row + z;
        const float u = q[0];
        const bool outside = u > 0.0f;
        const float g2 = axisNormSqr<LeafBlocks::QX>(q, outside) + axisNormSqr<LeafBlocks::QY>(q, outside) +
                         axisNormSqr<1>(q, outside);
        const float s = u / (std::sqrt(u * u + g2) + 1e-9f);
        out[z] = dx * (u - 0.3f * s * (std::sqrt(g2) - 1.0f));
    }
}

using Mask = Leaf::NodeMaskType;
using Words = std::array<std::uint64_t, 8>;  // word x holds bits y*8 + z
constexpr std::uint64_t kZ0 = 0x0101010101010101ull, kZ7 = 0x8080808080808080ull;

Words words(const Mask& m)
{
    Words w;
    for (int x = 0; x < 8; ++x) w[x] = m.getWord<std::uint64_t>(x);
    return w;
}

/// Voxels of a face-neighbour leaf (direction axis a, sign s) that the active voxels `w` of this
/// leaf reach by one face step: the neighbour's boundary layer facing this leaf.
Words spill(const Words& w, int a, int s)
{
    Words o{};
    for (int x = 0; x < 8; ++x) {
        if (a == 0) o[x] = x == (s > 0 ? 0 : 7) ? w[s > 0 ? 7 : 0] : 0;
        if (a == 1) o[x] = s > 0 ? (w[x] >> 56) : (w[x] << 56);
        if (a == 2) o[x] = s > 0 ? (w[x] & kZ7) >> 7 : (w[x] & kZ0) << 7;
    }
    return o;
}

/// tools::dilateActiveValues(.., 1, NN_FACE, IGNORE_TILES) by word operations on the leaf masks:
/// new voxels keep their (background) values; leaves are added where the band spills into a tile.
void dilateByOneFace(Tree& tree)
{
    std::vector<Leaf*> leaves;
    tree.getNodes(leaves);
    const std::size_t n = leaves.size();
    std::vector<Words> grown(n);
    struct Spill { openvdb::Coord origin; Words bits; };
    std::vector<std::vector<Spill>> missing(n);
    const openvdb::Coord dir[6] = {{-8, 0, 0}, {8, 0, 0}, {0, -8, 0}, {0, 8, 0}, {0, 0, -8}, {0, 0, 8}};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
        openvdb::tree::ValueAccessor<const Tree> acc(tree);
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const Words w = words(leaves[i]->getValueMask());
            Words g;
            for (int x = 0; x < 8; ++x)
                g[x] = w[x] | (w[x] << 8) | (w[x] >> 8) | ((w[x] << 1) & ~kZ0) | ((w[x] >> 1) & ~kZ7) |
                       (x > 0 ? w[x - 1] : 0) | (x < 7 ? w[x + 1] : 0);
            for (int k = 0; k < 6; ++k) {
                const int a = k / 2, s = k % 2 ? 1 : -1;
                const openvdb::Coord c = leaves[i]->origin() + dir[k];
                if (const Leaf* nb = acc.probeConstLeaf(c)) {
                    const Words in = spill(words(nb->getValueMask()), a, -s);  // its layer facing us
                    for (int x = 0; x < 8; ++x) g[x] |= in[x];
                } else {
                    const Words out = spill(w, a, s);
                    if (std::any_of(out.begin(), out.end(), [](std::uint64_t v) { return v != 0; }))
                        missing[i].push_back({c, out});
                }
            }
            grown[i] = g;
        }
    });
    for (std::size_t i = 0; i < n; ++i) {
        Mask& m = leaves[i]->getValueMask();
        for (int x = 0; x < 8; ++x) m.getWord<std::uint64_t>(x) = grown[i][x];
    }
    for (const auto& list : missing)  // in leaf order: deterministic
        for (const Spill& sp : list) {
            Leaf* leaf = tree.touchLeaf(sp.origin);  // filled with the tile's (background) value, inactive
            Mask& m = leaf->getValueMask();
            for (int x = 0; x < 8; ++x) m.getWord<std::uint64_t>(x) |= sp.bits[x];
        }
}

}  // namespace

void redistanceBand(openvdb::FloatGrid& grid, int iterations)
{
    RedistanceWorkspace work;
    redistanceBand(grid, iterations, work);
}

void redistanceBand(openvdb::FloatGrid& grid, int iterations, RedistanceWorkspace& work)
{
    Tree& tree = grid.tree();
    const float dx = float(grid.voxelSize()[0]), bg = tree.background();
    dilateByOneFace(tree);
    openvdb::tree::LeafManager<Tree> leaves(tree);
    const LeafBlocks blocks(leaves);
    const std::size_t n = leaves.leafCount();
    std::vector<float>& cur = work.cur;
    std::vector<float>& nxt = work.next;
    cur.resize(n * Leaf::SIZE);
    nxt.resize(n * Leaf::SIZE);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
            std::copy_n(leaves.leaf(i).buffer().data(), Leaf::SIZE, &cur[i * Leaf::SIZE]);
    });
    for (int it = 0; it < iterations; ++it) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            float blk[LeafBlocks::Q * LeafBlocks::Q * LeafBlocks::Q];
            float row[8];
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                blocks.gatherWide(i, cur.data(), 1.0f / dx, blk);
                const Leaf& leaf = leaves.leaf(i);
                float* out = &nxt[i * Leaf::SIZE];
                const float* in = &cur[i * Leaf::SIZE];
                for (int x = 0; x < 8; ++x)
                    for (int y = 0; y < 8; ++y) {
                        const int o = (x << 6) | (y << 3);
                        const unsigned bits = unsigned(leaf.getValueMask().getWord<std::uint64_t>(x) >> (y * 8)) & 0xffu;
                        if (bits == 0) {
                            std::copy_n(in + o, 8, out + o);
                            continue;
                        }
                        normaliseRow(blk + (x + 3) * LeafBlocks::QX + (y + 3) * LeafBlocks::QY + 3, dx, row);
                        for (int z = 0; z < 8; ++z) out[o + z] = (bits >> z) & 1u ? row[z] : in[o + z];
                    }
            }
        });
        std::swap(cur, nxt);
    }
    // Write back; trim what left the band (as LevelSetTracker's TrimMode::kAll), then prune.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            Leaf& leaf = leaves.leaf(i);
            const float* v = &cur[i * Leaf::SIZE];
            for (auto on = leaf.beginValueOn(); on; ++on) {
                const float x = v[on.pos()];
                if (x <= -bg) leaf.setValueOff(on.pos(), -bg);
                else if (x >= bg) leaf.setValueOff(on.pos(), bg);
                else on.setValue(x);
            }
        }
    });
    openvdb::tools::pruneLevelSet(tree);
}

}  // namespace lsgrain
