#include "lsgrain/abrasion/leaf_blocks.h"

#include <cstdlib>
#include <map>
#include <tbb/parallel_for.h>

namespace lsgrain {
namespace {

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

/// dst[x*sx + y*sy + z] = scale * leaf value (x, y, z), for the 512 voxels of a leaf buffer.
void copyLeaf(const float* leaf, float scale, float* dst, int sx, int sy)
{
    for (int x = 0; x < 8; ++x)
        for (int y = 0; y < 8; ++y)
            for (int z = 0; z < 8; ++z) dst[x * sx + y * sy + z] = scale * leaf[(x << 6) + (y << 3) + z];
}

}  // namespace

LeafBlocks::LeafBlocks(const openvdb::tree::LeafManager<Tree>& leaves) : leaves_(leaves)
{
    const std::size_t n = leaves.leafCount();
    nbr_.resize(n);
    std::map<openvdb::Coord, std::size_t> index;
    for (std::size_t i = 0; i < n; ++i) index.emplace(leaves.leaf(i).origin(), i);
    const Tree& tree = leaves.tree();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
        openvdb::tree::ValueAccessor<const Tree> acc(tree);
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const openvdb::Coord o = leaves.leaf(i).origin();
            for (int k = 0; k < 18; ++k) {
                const openvdb::Coord c = o + openvdb::Coord(kOffsets[k].x() * 8, kOffsets[k].y() * 8, kOffsets[k].z() * 8);
                const auto f = index.find(c);
                nbr_[i].index[k] = f != index.end() ? f->second : kNone;
                nbr_[i].value[k] = f != index.end() ? 0.0f : acc.getValue(c);
            }
        }
    });
}

void LeafBlocks::gather(std::size_t i, float scale, float* blk) const
{
    copyLeaf(leaves_.leaf(i).buffer().data(), scale, blk + SX + SY + 1, SX, SY);
    const Neighbours& nb = nbr_[i];
    for (int k = 0; k < 18; ++k) {
        const openvdb::Coord d = kOffsets[k];
        // Per axis: -1 -> block index 0 from the neighbour's 7; 0 -> 1..8 from 0..7; +1 -> 9 from 0.
        int src0[3], dst0[3], cnt[3];
        for (int a = 0; a < 3; ++a) {
            src0[a] = d[a] < 0 ? 7 : 0;
            dst0[a] = d[a] < 0 ? 0 : d[a] > 0 ? 9 : 1;
            cnt[a] = d[a] == 0 ? 8 : 1;
        }
        const float* src = nb.index[k] != kNone ? leaves_.leaf(nb.index[k]).buffer().data() : nullptr;
        const float tile = scale * nb.value[k];
        for (int x = 0; x < cnt[0]; ++x)
            for (int y = 0; y < cnt[1]; ++y) {
                float* out = blk + (dst0[0] + x) * SX + (dst0[1] + y) * SY + dst0[2];
                if (!src) {
                    for (int z = 0; z < cnt[2]; ++z) out[z] = tile;
                    continue;
                }
                const float* in = src + ((src0[0] + x) << 6) + ((src0[1] + y) << 3) + src0[2];
                for (int z = 0; z < cnt[2]; ++z) out[z] = scale * in[z];
            }
    }
}

void LeafBlocks::gatherWide(std::size_t i, const float* data, float scale, float* blk) const
{
    copyLeaf(data + i * Leaf::SIZE, scale, blk + 3 * (QX + QY + 1), QX, QY);
    const Neighbours& nb = nbr_[i];
    for (int k = 0; k < 18; ++k) {
        const openvdb::Coord d = kOffsets[k];
        if (std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z()) != 1) continue;  // faces only
        const float* src = nb.index[k] != kNone ? data + nb.index[k] * Leaf::SIZE : nullptr;
        const float tile = scale * nb.value[k];
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = d[a] < 0 ? 0 : d[a] > 0 ? 11 : 3;
            hi[a] = d[a] < 0 ? 2 : d[a] > 0 ? 13 : 10;
        }
        for (int x = lo[0]; x <= hi[0]; ++x)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int z = lo[2]; z <= hi[2]; ++z)
                    blk[x * QX + y * QY + z] =
                        src ? scale * src[(((x + 5) & 7) << 6) | (((y + 5) & 7) << 3) | ((z + 5) & 7)] : tile;
    }
}

}  // namespace lsgrain
