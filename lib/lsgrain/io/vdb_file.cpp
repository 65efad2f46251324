#include "lsgrain/io/vdb_file.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"
#include "lsgrain/io/check_vdb_file.h"
#include "lsgrain/io/input_file.h"
#include "lsgrain/levelset/check_level_set.h"
#include "lsgrain/levelset/widen_band.h"
#include "lsgrain/particle_options.h"
#include "lsgrain/version.h"

#include <filesystem>
#include <sstream>

namespace lsgrain {

namespace {

/// The bytes openvdb::io::File::write puts in a file (a seekable archive: grid offsets filled in),
/// made in memory, so that we write them with checked I/O (io::File ignores write errors).
class VdbBytes : public openvdb::io::Archive {
public:
    std::string of(const openvdb::GridPtrVec& grids, const openvdb::MetaMap& meta) const
    {
        std::ostringstream os(std::ios_base::out | std::ios_base::binary);
        Archive::write(os, grids, /*seekable=*/true, meta);
        if (!os) OPENVDB_THROW(openvdb::IoError, "cannot serialise the grids");
        return os.str();
    }
};

}  // namespace

void writeVdb(const std::string& path, const openvdb::GridPtrVec& grids)
{
    openvdb::initialize();
    std::string bytes;
    try {
        openvdb::MetaMap meta;
        meta.insertMeta("creator", openvdb::StringMetadata(std::string("lsgrain ") + LSGRAIN_VERSION));
        bytes = VdbBytes().of(grids, meta);
    } catch (const openvdb::Exception& e) {
        throw Error(path + ": cannot write VDB: " + e.what());
    }
    AtomicFile out(path);
    out.write(bytes);
    out.commit();
}

std::vector<openvdb::FloatGrid::Ptr> readLevelSets(const std::string& path, const WarningSink& warnings)
{
    openvdb::initialize();
    checkInputFile(path);
    // Our walk first (OpenVDB 10.0's reader trusts sizes in the file), then OpenVDB reads only the
    // float grids the walk checked.
    const std::vector<VdbGridEntry> entries = checkVdbFile(path);
    std::vector<openvdb::FloatGrid::Ptr> out;
    try {
        openvdb::io::File file(path);
        file.open(/*delayLoad=*/false);
        for (const VdbGridEntry& e : entries) {
            if (!e.isFloat) continue;
            auto f = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid(e.name));
            if (f && f->getGridClass() == openvdb::GRID_LEVEL_SET) out.push_back(f);
        }
        file.close();
    } catch (const std::exception& e) {
        throw Error(path + ": cannot read VDB: " + e.what());
    }
    if (out.empty()) throw Error(path + ": holds no float level-set grid");
    const double band = ParticleOptions{}.halfWidthVoxels;
    for (auto& g : out) {
        const std::string context = path + ": grid '" + g->getName() + "'";
        checkLevelSet(*g, context);
        const double w = bandHalfWidthVoxels(*g);
        if (w >= 0.999 * band) continue;
        g = widenBand(*g, band);
        warn(warnings, context + ": narrow band of " + num(w) + " voxels widened to " + num(band) +
                           " voxels each side (the band the abrasion flow needs)");
    }
    return out;
}

openvdb::FloatGrid::Ptr levelSetNamed(const std::vector<openvdb::FloatGrid::Ptr>& grids, const std::string& name,
                                      const std::string& path)
{
    for (const auto& g : grids)
        if (name.empty() || g->getName() == name) return g;
    throw Error(path + ": no level-set grid named '" + name + "'");
}

openvdb::FloatGrid::Ptr readLevelSet(const std::string& path, const std::string& name)
{
    return levelSetNamed(readLevelSets(path), name, path);
}

}  // namespace lsgrain
