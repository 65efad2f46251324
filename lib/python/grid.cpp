// lsgrain.Grid (a level set), VDB files, particles from meshes, and measurement.
#include "py_support.h"

#include "lsgrain/defaults.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/mesh/clean_mesh.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure.h"
#include "lsgrain/shape/measure_files.h"
#include "lsgrain/shape/measure_level_set.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <variant>

namespace lsgrain::python {
namespace {

using Coord3 = std::array<int, 3>;

py::dict metadataDict(const openvdb::FloatGrid& g)
{
    py::dict d;
    for (auto it = g.beginMeta(); it != g.endMeta(); ++it) {
        const openvdb::Metadata& v = *it->second;
        if (auto s = dynamic_cast<const openvdb::StringMetadata*>(&v)) d[py::str(it->first)] = s->value();
        else if (auto x = dynamic_cast<const openvdb::DoubleMetadata*>(&v)) d[py::str(it->first)] = x->value();
        else if (auto f = dynamic_cast<const openvdb::FloatMetadata*>(&v)) d[py::str(it->first)] = f->value();
        else if (auto i = dynamic_cast<const openvdb::Int32Metadata*>(&v)) d[py::str(it->first)] = i->value();
        else if (auto l = dynamic_cast<const openvdb::Int64Metadata*>(&v)) d[py::str(it->first)] = l->value();
        else if (auto b = dynamic_cast<const openvdb::BoolMetadata*>(&v)) d[py::str(it->first)] = b->value();
        else d[py::str(it->first)] = v.str();
    }
    return d;
}

// Active voxels in the tree's (deterministic) leaf order: (ijk (N, 3) int32, values (N,) float32).
py::tuple activeVoxels(const Grid& g)
{
    const auto n = py::ssize_t(g.grid->activeVoxelCount());
    py::array_t<std::int32_t> ijk({n, py::ssize_t(3)});
    py::array_t<float> values(n);
    auto w = ijk.mutable_unchecked<2>();
    auto v = values.mutable_unchecked<1>();
    py::ssize_t i = 0;
    for (auto it = g.grid->cbeginValueOn(); it && i < n; ++it) {
        // Active tiles (none in a narrow band) would cover many voxels: expand them voxel by voxel.
        openvdb::CoordBBox box;
        it.getBoundingBox(box);
        for (auto c = box.begin(); c && i < n; ++c, ++i) {
            for (int k = 0; k < 3; ++k) w(i, k) = (*c)[k];
            v(i) = *it;
        }
    }
    return py::make_tuple(ijk, values);
}

// Values of every voxel of the index box [lo, hi] (inclusive), active or not: a (nx, ny, nz)
// float32 array indexed [i - lo_i, j - lo_j, k - lo_k] (a copy).
py::array_t<float> dense(const Grid& g, const Coord3& lo, const Coord3& hi)
{
    std::array<py::ssize_t, 3> n{};
    for (int k = 0; k < 3; ++k) {
        if (hi[k] < lo[k]) throw Error("dense: the box's upper corner lies below its lower corner");
        n[k] = py::ssize_t(hi[k]) - lo[k] + 1;
    }
    if (double(n[0]) * n[1] * n[2] * 4 > 8e9) throw Error("dense: a box of more than 8 GB");
    py::array_t<float> a({n[0], n[1], n[2]});
    auto w = a.mutable_unchecked<3>();
    auto acc = g.grid->getConstAccessor();
    for (py::ssize_t i = 0; i < n[0]; ++i)
        for (py::ssize_t j = 0; j < n[1]; ++j)
            for (py::ssize_t k = 0; k < n[2]; ++k)
                w(i, j, k) = acc.getValue(openvdb::Coord(lo[0] + int(i), lo[1] + int(j), lo[2] + int(k)));
    return a;
}

ParticleOptions particleOptions(int resolution, double voxelSize, double halfWidth, double density, double eps)
{
    ParticleOptions o;
    o.resolution = resolution, o.voxelSize = voxelSize, o.halfWidthVoxels = halfWidth, o.density = density;
    o.epsilonVoxels = eps;
    validate(o);
    return o;
}

LoadedMesh loaded(const std::variant<std::string, Mesh>& source, const std::string& units, const std::string& name,
                  LongCall& call)
{
    MeshLoadOptions load;
    load.units = parseLengthUnit(units);
    if (auto path = std::get_if<std::string>(&source)) {
        checkPath("source", *path);
        return loadMesh(*path, load, call.warnings());
    }
    LoadedMesh lm;
    lm.source = name.empty() ? "mesh" : name;
    lm.mesh = cleanMesh(std::get<Mesh>(source), lm.source, load.clean, lm.report, call.warnings());
    return lm;
}

}  // namespace

static void bindGridClass(py::module_& m)
{
    py::class_<Grid>(m, "Grid",
                     "A narrow-band level set (openvdb FloatGrid): metres, positive outside. Shared, not copied:\n"
                     "use copy() for an independent grid.")
        .def_property(
            "name", [](const Grid& g) { return g.grid->getName(); },
            [](Grid& g, const std::string& n) { g.grid->setName(n); })
        .def_property_readonly("voxel_size_m", [](const Grid& g) { return g.grid->voxelSize()[0]; })
        .def_property_readonly("background_m", [](const Grid& g) { return double(g.grid->background()); },
                               "the band's half-width: the value outside it")
        .def_property_readonly("active_voxel_count", [](const Grid& g) { return g.grid->activeVoxelCount(); })
        .def_property_readonly(
            "index_bbox",
            [](const Grid& g) {
                const auto b = g.grid->evalActiveVoxelBoundingBox();
                return py::make_tuple(Coord3{b.min()[0], b.min()[1], b.min()[2]}, Coord3{b.max()[0], b.max()[1], b.max()[2]});
            },
            "(lo, hi) index corners of the active voxels, inclusive")
        .def_property_readonly("metadata", [](const Grid& g) { return metadataDict(*g.grid); })
        .def("active_voxels", &activeVoxels, "(ijk (N, 3) int32, values (N,) float32, m): copies")
        .def("dense", &dense, py::arg("lo"), py::arg("hi"),
             "Every voxel of the index box [lo, hi] (inclusive) as an (nx, ny, nz) float32 array (a copy).")
        .def(
            "index_to_world",
            [](const Grid& g, const std::array<double, 3>& ijk) {
                const auto p = g.grid->indexToWorld(openvdb::Vec3d(ijk[0], ijk[1], ijk[2]));
                return std::array<double, 3>{p[0], p[1], p[2]};
            },
            py::arg("ijk"), "World position (m) of an index-space point.")
        .def(
            "to_mesh",
            [](const Grid& g, double iso) {
                py::gil_scoped_release release;
                return levelSetToMesh(*g.grid, iso);
            },
            py::arg("iso_m") = 0.0, "The iso-surface at iso_m (m) as a Mesh.")
        .def("copy", [](const Grid& g) { return Grid{g.grid->deepCopy()}; }, "A deep copy.")
        .def("__repr__", [](const Grid& g) {
            return "<lsgrain.Grid '" + g.grid->getName() + "': voxel " + num(g.grid->voxelSize()[0]) + " m, " +
                   std::to_string(g.grid->activeVoxelCount()) + " active voxels>";
        });

}

static void bindGridFiles(py::module_& m)
{
    m.def(
        "read_vdb",
        [](const std::string& path) {
            checkPath("path", path);
            LongCall call;
            std::vector<Grid> out;
            for (auto& g : readLevelSets(path, call.warnings())) out.push_back({g});
            call.check();
            return out;
        },
        py::arg("path"),
        "Every float level-set grid of a .vdb file (checked: corrupt, NaN, inside-out or empty\n"
        "grids raise lsgrain.Error naming the file). A band thinner than 5 voxels (other tools write 3)\n"
        "is widened to 5, with a UserWarning naming the grid.");
    m.def(
        "write_vdb",
        [](const std::string& path, const std::vector<Grid>& grids) {
            checkPath("path", path);
            if (grids.empty()) throw Error(path + ": no grids to write");
            openvdb::GridPtrVec v;
            for (const auto& g : grids) v.push_back(g.grid);
            writeVdb(path, v);
        },
        py::arg("path"), py::arg("grids"), "Write grids to a .vdb file (atomically: a temporary, then a rename).");

    m.def(
        "make_particle",
        [](const std::variant<std::string, Mesh>& source, int resolution, double voxelSize, double halfWidth,
           const std::string& units, const std::string& name) {
            const ParticleOptions o = particleOptions(resolution, voxelSize, halfWidth, kDefaultDensity, 1.5);
            LongCall call;
            const LoadedMesh lm = loaded(source, units, name, call);
            call.check();
            py::gil_scoped_release release;
            return Grid{makeParticle(lm, o, name)};
        },
        py::arg("source"), py::arg("resolution") = 50, py::arg("voxel_size_m") = 0.0,
        py::arg("half_width_voxels") = 5.0, py::arg("units") = "m", py::arg("name") = "",
        "A level-set particle from a mesh file (path) or a Mesh: voxel = D_eq / resolution, or\n"
        "voxel_size_m when > 0; a band of half_width_voxels each side. units: of a file's coordinates.");

}

static void bindMeasures(py::module_& m)
{
    m.def(
        "measure",
        [](const Grid& g, double density, double eps) {
            py::gil_scoped_release release;
            return measureLevelSet(*g.grid, density, eps);
        },
        py::arg("grid"), py::arg("density_kg_m3") = kDefaultDensity, py::arg("epsilon_voxels") = 1.5,
        "Mass properties (Appendix A.2-A.4) and shape indices (section 2.1) of a level-set particle.");
    m.def(
        "measure_mesh_file",
        [](const std::string& path, const std::string& units, int resolution, double voxelSize, double density,
           double halfWidth, double eps) {
            const ParticleOptions o = particleOptions(resolution, voxelSize, halfWidth, density, eps);
            LongCall call;
            const LoadedMesh lm = loaded(path, units, "", call);
            call.check();
            py::gil_scoped_release release;
            return measureLoadedMesh(lm, o);
        },
        py::arg("path"), py::arg("units") = "m", py::arg("resolution") = 50, py::arg("voxel_size_m") = 0.0,
        py::arg("density_kg_m3") = kDefaultDensity, py::arg("half_width_voxels") = 5.0, py::arg("epsilon_voxels") = 1.5,
        "What `lsgrain shape FILE` measures: load and repair the mesh, build its level set, measure it.");
    m.def(
        "measure_files",
        [](const std::vector<std::string>& inputs, const std::string& units, int resolution, double voxelSize, double density,
           bool skipBad, const py::object& progress) {
            checkPaths("inputs", inputs);
            MeasureFilesOptions o;
            o.particle = particleOptions(resolution, voxelSize, 5.0, density, 1.5);
            o.load.units = parseLengthUnit(units);
            o.skipBad = skipBad;
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            return call.run<MeasureFilesResult>([&] { return measureFiles(inputs, o, cb); }).rows;
        },
        py::arg("inputs"), py::arg("units") = "m", py::arg("resolution") = 50, py::arg("voxel_size_m") = 0.0,
        py::arg("density_kg_m3") = kDefaultDensity, py::arg("skip_bad") = false, py::arg("progress") = py::none(),
        "What `lsgrain shape FILES...` measures, in parallel: [ShapeRecord] in input order. A bad input\n"
        "raises lsgrain.Error, or with skip_bad=True is skipped with a warning. progress(p: Progress):\n"
        "each finished file (p.stage 'finished', p.item its stem). Releases the GIL; Ctrl-C raises\n"
        "KeyboardInterrupt.");
}

// The Grid class, .vdb files and particles, the shape measures.
void bindGrid(py::module_& m)
{
    bindGridClass(m);
    bindGridFiles(m);
    bindMeasures(m);
}

}  // namespace lsgrain::python
