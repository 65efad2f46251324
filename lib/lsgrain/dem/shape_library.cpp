#include "lsgrain/dem/shape_library.h"

#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/particle_options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <openvdb/tools/ValueTransformer.h>

namespace lsgrain {

std::vector<std::shared_ptr<const Shape>> loadShapeLibrary(const std::vector<std::string>& files, const ShapeLibraryOptions& o)
{
    if (files.empty()) throw Error("shape library: no files");
    if (!o.scales.empty() && o.scales.size() != files.size())
        throw Error("shape library: " + std::to_string(o.scales.size()) + " scales for " + std::to_string(files.size()) + " files");
    std::vector<std::shared_ptr<const Shape>> out;
    for (std::size_t i = 0; i < files.size(); ++i) try {
        const std::string& f = files[i];
        const double scale = o.scales.empty() ? o.scale : o.scales[i];
        openvdb::FloatGrid::Ptr g;
        if (std::filesystem::path(f).extension() == ".vdb") {
            g = readLevelSet(f, o.grid);
        } else {
            MeshLoadOptions mo;
            mo.units = o.units;
            ParticleOptions po;
            po.resolution = o.resolution;
            // (the grid carries no density: the shape's mass uses o.density below)
            g = makeParticle(loadMesh(f, mo), po);
        }
        // OpenVDB refuses a map this fine ("ArithmeticError: Non-zero scale values required").
        const double dx = g->voxelSize()[0] * scale;
        if (!(dx >= kMinVoxelSize && dx <= kMaxVoxelSize))
            throw Error(f + ": shapes.scale = " + num(scale) + " gives voxels of " + num(dx) + " m, outside the " + num(kMinVoxelSize) + " to " +
                        num(kMaxVoxelSize) + " m a level set may have");
        if (scale != 1) {
            g = g->deepCopy();
            const float s = float(scale);
            openvdb::tools::foreach (g->beginValueAll(), [s](const openvdb::FloatGrid::ValueAllIter& it) { it.setValue(*it * s); });
            g->tree().root().setBackground(g->background() * s, false);
            g->transform().postScale(scale);
        }
        try {
            out.push_back(std::make_shared<const Shape>(Shape::fromLevelSet(*g, {o.density, o.nodes, 1})));
        } catch (const Error& e) {
            throw Error(f + ": " + e.what());
        }
    } catch (const openvdb::Exception& e) {  // a level set OpenVDB cannot transform or read: name the file
        throw Error(files[i] + ": " + e.what());
    }
    return out;
}

double medianDiameter(const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& which)
{
    std::vector<double> d;
    for (int s : which) d.push_back(std::cbrt(6 * shapes[std::size_t(s)]->volume() / M_PI));
    if (d.empty()) return 0;
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    return d[d.size() / 2];
}

}  // namespace lsgrain
