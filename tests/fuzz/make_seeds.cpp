// Seed corpora for the fuzz targets, written by our own code: lsgrain_fuzz_seeds OUT SOURCE_DIR
// makes OUT/<target>/ for mesh_{stl,obj,ply,off}, toml, vdb, checkpoint and grading.
#include "../support.h"
#include "fuzz_common.h"

#include "lsgrain/io/vdb_file.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/study/grading.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <openvdb/tools/LevelSetSphere.h>
#include <sstream>

namespace fs = std::filesystem;

namespace {

void put(const fs::path& p, const std::string& bytes)
{
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    return s.str();
}

// The formats saveMesh does not write (ASCII STL, ASCII PLY, OFF), by hand.
std::string asciiStl(const lsgrain::Mesh& m)
{
    std::ostringstream s;
    s << "solid seed\n";
    for (const auto& t : m.triangles) {
        s << " facet normal 0 0 0\n  outer loop\n";
        for (int i : t) s << "   vertex " << m.vertices[i].transpose() << "\n";
        s << "  endloop\n endfacet\n";
    }
    s << "endsolid seed\n";
    return s.str();
}

std::string asciiPly(const lsgrain::Mesh& m)
{
    std::ostringstream s;
    s << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\nelement face " << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : m.vertices) s << v.transpose() << "\n";
    for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return s.str();
}

std::string off(const lsgrain::Mesh& m)
{
    std::ostringstream s;
    s << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
    for (const auto& v : m.vertices) s << v.transpose() << "\n";
    for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return s.str();
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: lsgrain_fuzz_seeds OUT SOURCE_DIR\n";
        return 1;
    }
    const fs::path out = argv[1], src = argv[2];
    try {
        // Meshes: an icosahedron and an 80-face icosphere (20 mm) and a box, in every format.
        lsgrain::Mesh ico = test::icosphere(0), sphere = test::icosphere(1), box = test::box(0.01, 0.007, 0.004, 1);
        for (auto* m : {&ico, &sphere})
            for (auto& v : m->vertices) v *= 0.01;
        const std::pair<const char*, const lsgrain::Mesh*> meshes[] = {{"ico", &ico}, {"sphere", &sphere}, {"box", &box}};
        for (const auto& [name, m] : meshes) {
            for (const char* ext : {"stl", "obj", "ply"}) {
                fs::create_directories(out / (std::string("mesh_") + ext));
                lsgrain::saveMesh(*m, (out / (std::string("mesh_") + ext) / (std::string(name) + "." + ext)).string());
            }
            put(out / "mesh_stl" / (std::string(name) + "_ascii.stl"), asciiStl(*m));
            put(out / "mesh_ply" / (std::string(name) + "_ascii.ply"), asciiPly(*m));
            put(out / "mesh_off" / (std::string(name) + ".off"), off(*m));
        }
        // Triaxial configs and grading limits: the documented examples.
        for (const auto& e : fs::directory_iterator(src / "docs/examples")) {
            const std::string ext = e.path().extension().string();
            if (ext == ".toml") put(out / "toml" / e.path().filename(), slurp(e.path()));
            if (ext == ".csv") put(out / "grading" / e.path().filename(), slurp(e.path()));
        }
        put(out / "grading/written.csv", lsgrain::gradingCsv({{10, 0, 5}, {20, 10, 50.5}, {40, 100, 100}}));
        // VDB: a coarse level-set sphere, alone and beside a second grid.
        openvdb::initialize();
        auto a = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.01f, openvdb::Vec3f(0, 0, 0), 0.0025f, 3.0f);
        auto b = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.005f, openvdb::Vec3f(0.001f, 0, 0), 0.002f, 2.0f);
        a->setName("A00.0"), b->setName("A05.0");
        fs::create_directories(out / "vdb");
        lsgrain::writeVdb((out / "vdb/sphere.vdb").string(), {a});
        lsgrain::writeVdb((out / "vdb/two_grids.vdb").string(), {a, b});
        // Small files through each of checkVdbFile's paths: zip, mask compression only, half floats with blosc, an
        // instance beside a vector grid.
        auto c = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.004f, openvdb::Vec3f(0, 0, 0), 0.001f, 3.0f);
        c->setName("small");
        auto half = c->deepCopy();
        half->setSaveFloatAsHalf(true);
        auto instance = c->copy();
        instance->setName("instance");
        auto vec = openvdb::Vec3SGrid::create();
        vec->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec3s(1, 2, 3));
        const std::pair<const char*, std::uint32_t> modes[] = {
            {"zip.vdb", openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK},
            {"mask_only.vdb", openvdb::io::COMPRESS_ACTIVE_MASK},
            {"half_blosc.vdb", openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK}};
        for (const auto& [name, mode] : modes) {
            openvdb::io::File f((out / "vdb" / name).string());
            f.setCompression(mode);
            f.write(mode == openvdb::io::COMPRESS_ACTIVE_MASK ? openvdb::GridPtrVec{c, vec, instance} : openvdb::GridPtrVec{mode & openvdb::io::COMPRESS_BLOSC ? half : c});
            f.close();
        }
        // Checkpoints of the fuzz target's simulation: before the first step, and in contact.
        auto sim = fuzz::checkpointSimulation(true);
        for (const char* name : {"start.bin", "contact.bin"}) {
            std::ostringstream s;
            sim->save(s);
            put(out / "checkpoint" / name, s.str());
            sim->run(200);
        }
    } catch (const std::exception& e) {
        std::cerr << "lsgrain_fuzz_seeds: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
