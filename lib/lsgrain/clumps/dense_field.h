// DenseField: a float per voxel over an index box of a grid's lattice (x fastest), the working
// arrays of the sphere placement.
#pragma once
#include <openvdb/openvdb.h>
#include <vector>

namespace lsgrain {

struct DenseField {
    openvdb::Coord origin;                 ///< index of the first voxel
    int nx = 0, ny = 0, nz = 0;
    std::vector<float> values;

    DenseField() = default;
    DenseField(const openvdb::CoordBBox& box, float fill)
        : origin(box.min()), nx(box.dim().x()), ny(box.dim().y()), nz(box.dim().z()),
          values(std::size_t(nx) * ny * nz, fill)
    {
    }
    std::size_t index(int i, int j, int k) const { return (std::size_t(k) * ny + j) * nx + i; }
    float& at(int i, int j, int k) { return values[index(i, j, k)]; }
    float at(int i, int j, int k) const { return values[index(i, j, k)]; }
};

}  // namespace lsgrain
