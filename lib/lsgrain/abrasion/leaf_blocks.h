// LeafBlocks: for every leaf of a float tree, its 18 face and edge neighbours (leaf index or the
// tile value there), and the gather of a padded 10^3 block (the leaf plus one layer of its
// neighbours, scaled) that the 19-point curvature stencil reads. Built once per band topology;
// gathering allocates nothing. Internal to FireyFlow.
#pragma once
#include <array>
#include <cstddef>
#include <openvdb/openvdb.h>
#include <openvdb/tree/LeafManager.h>
#include <vector>

namespace lsgrain {

class LeafBlocks {
public:
    static constexpr int P = 10;           ///< padded block edge: 8 + 1 each side
    static constexpr int SX = P * P, SY = P;  ///< strides (z fastest, as in OpenVDB leaves)
    using Tree = openvdb::FloatTree;
    using Leaf = Tree::LeafNodeType;

    /// Neighbour table of every leaf of `leaves` (TBB-parallel).
    explicit LeafBlocks(const openvdb::tree::LeafManager<Tree>& leaves);

    /// blk[(x+1)*SX + (y+1)*SY + z+1] = scale * phi of leaf i at (x, y, z), x, y, z in -1..8
    /// (corner entries of the block are left unset: the 19-point stencil does not read them).
    void gather(std::size_t i, float scale, float* blk) const;

    static constexpr int Q = 14;              ///< wide block edge: 8 + 3 each side
    static constexpr int QX = Q * Q, QY = Q;  ///< its strides
    /// blk[(x+3)*QX + (y+3)*QY + z+3] = scale * value of leaf i at (x, y, z) for the leaf and 3 layers
    /// of its 6 face neighbours (the reach of HJ-WENO5 along each axis; other entries unset),
    /// values taken from `data` (512 per leaf, in leaf order) or the tile value where no leaf is.
    void gatherWide(std::size_t i, const float* data, float scale, float* blk) const;

private:
    static constexpr std::size_t kNone = ~std::size_t(0);
    struct Neighbours {
        std::array<std::size_t, 18> index;
        std::array<float, 18> value;
    };
    const openvdb::tree::LeafManager<Tree>& leaves_;
    std::vector<Neighbours> nbr_;
};

}  // namespace lsgrain
