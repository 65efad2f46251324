// The lsgrain Python module (docs/python.md): errors, meshes, APSS curvatures and shape records.
// Grids, VDB files, particles and measurement are in grid.cpp; abrasion in abrasion.cpp; triaxial
// runs in triaxial.cpp.
#include "py_support.h"

#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/mesh/clean_mesh.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/progress.h"
#include "lsgrain/shape/measure.h"
#include "lsgrain/version.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace lsgrain::python {
namespace {

using Vertices = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Triangles = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// Refuses arrays whose values would be changed by the cast: complex (the imaginary part dropped),
/// and for indices anything but integers (or floats that hold whole numbers); objects and strings.
void checkArrayKind(const py::array& a, const char* name, bool indices)
{
    const char k = a.dtype().kind();
    if (k == 'c') throw py::value_error(std::string(name) + ": complex values (give real numbers)");
    if (k != 'f' && k != 'i' && k != 'u' && k != 'b')
        throw py::type_error(std::string(name) + ": expected a numeric array, got dtype " + std::string(py::str(a.dtype())));
    if (indices && k == 'f') {
        const py::module_ np = py::module_::import("numpy");
        if (!np.attr("all")(np.attr("equal")(a, np.attr("floor")(a))).cast<bool>()) throw py::value_error(std::string(name) + ": vertex indices must be whole numbers");
    }
}

Mesh meshFromArrays(const py::object& vo, const py::object& to)
{
    const py::array va = py::module_::import("numpy").attr("asarray")(vo), ta = py::module_::import("numpy").attr("asarray")(to);
    checkArrayKind(va, "vertices", false);
    checkArrayKind(ta, "triangles", true);
    const Vertices v = Vertices::ensure(va);
    const Triangles t = Triangles::ensure(ta);
    if (!v || !t) throw py::error_already_set();
    if (v.ndim() != 2 || v.shape(1) != 3) throw Error("vertices: expected an (N, 3) array");
    if (t.ndim() != 2 || t.shape(1) != 3) throw Error("triangles: expected an (M, 3) array");
    Mesh mesh;
    const auto vv = v.unchecked<2>();
    for (py::ssize_t i = 0; i < v.shape(0); ++i) {
        Eigen::Vector3d p(vv(i, 0), vv(i, 1), vv(i, 2));
        if (!p.allFinite()) throw Error("vertices: row " + std::to_string(i) + " is not finite");
        mesh.vertices.push_back(p);
    }
    const auto tt = t.unchecked<2>();
    for (py::ssize_t i = 0; i < t.shape(0); ++i) {
        std::array<int, 3> tri{};
        for (int k = 0; k < 3; ++k) {
            const std::int64_t x = tt(i, k);
            if (x < 0 || x >= v.shape(0))
                throw Error("triangles: row " + std::to_string(i) + " names vertex " + std::to_string(x) + " of " +
                            std::to_string(v.shape(0)));
            tri[k] = int(x);
        }
        mesh.triangles.push_back(tri);
    }
    return mesh;
}

py::array_t<double> vertexArray(const Mesh& m)
{
    py::array_t<double> a({py::ssize_t(m.vertices.size()), py::ssize_t(3)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        for (int k = 0; k < 3; ++k) w(i, k) = m.vertices[i][k];
    return a;
}

py::array_t<std::int32_t> triangleArray(const Mesh& m)
{
    py::array_t<std::int32_t> a({py::ssize_t(m.triangles.size()), py::ssize_t(3)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) w(i, k) = m.triangles[i][k];
    return a;
}

py::dict reportDict(const MeshReport& r)
{
    py::dict d;
    d["input_vertices"] = r.inputVertices, d["input_triangles"] = r.inputTriangles;
    d["welded_vertices"] = r.weldedVertices, d["degenerate_dropped"] = r.degenerateDropped;
    d["boundary_edges"] = r.boundaryEdges, d["non_manifold_edges"] = r.nonManifoldEdges;
    d["shells"] = r.shells, d["void_shells"] = r.voidShells, d["stray_shells_dropped"] = r.strayShellsDropped;
    d["reoriented_triangles"] = r.reorientedTriangles, d["inside_out_flipped"] = r.insideOutFlipped;
    d["volume_m3"] = r.volume;
    return d;
}

}  // namespace

py::dict recordDict(const ShapeRecord& r)
{
    py::dict d;
    d["name"] = r.name, d["source"] = r.source, d["resolution"] = r.resolution, d["voxel_size_m"] = r.voxelSize;
    d["density_kg_m3"] = r.mass.density, d["volume_m3"] = r.mass.volume, d["mass_kg"] = r.mass.mass;
    d["deq_m"] = r.indices.deq, d["L_m"] = r.indices.L, d["I_m"] = r.indices.I, d["S_m"] = r.indices.S;
    d["flakiness"] = r.indices.flakiness, d["elongation"] = r.indices.elongation, d["zingg"] = r.indices.zingg;
    d["alpha_p_deg"] = r.indices.alphaPDeg, d["area_m2"] = r.indices.area, d["sphericity"] = r.indices.sphericity;
    return d;
}

static void bindMeshClass(py::module_& m)
{
    py::class_<Mesh>(m, "Mesh", "A triangle mesh in metres, outward wound. Arrays are copies.")
        .def(py::init(&meshFromArrays), py::arg("vertices"), py::arg("triangles"),
             "From an (N, 3) float array of vertices (m) and an (M, 3) int array of vertex indices.")
        .def_property_readonly("vertices", &vertexArray, "(N, 3) float64 array, m (a copy)")
        .def_property_readonly("triangles", &triangleArray, "(M, 3) int32 array of vertex indices (a copy)")
        .def_property_readonly("volume_m3", &signedVolume, "signed volume, m^3 (positive when outward wound)")
        .def("__repr__", [](const Mesh& x) {
            return "<lsgrain.Mesh " + std::to_string(x.vertices.size()) + " vertices, " +
                   std::to_string(x.triangles.size()) + " triangles>";
        });

}

static void bindMeshCalls(py::module_& m)
{
    m.def(
        "load_mesh",
        [](const std::string& path, const std::string& units, double strayShellFraction) {
            checkPath("path", path);
            MeshLoadOptions o;
            o.units = parseLengthUnit(units);
            o.clean.strayShellFraction = strayShellFraction;
            LongCall call;
            const LoadedMesh l = loadMesh(path, o, call.warnings());
            call.check();
            return py::make_tuple(l.mesh, reportDict(l.report));
        },
        py::arg("path"), py::arg("units") = "m", py::arg("stray_shell_fraction") = 0.01,
        "Read a particle surface (STL, OBJ, PLY, OFF), scale it to metres and repair it into a closed\n"
        "solid. units: of the file's coordinates, 'm', 'cm' or 'mm'. Returns (Mesh, report dict).\n"
        "Raises lsgrain.Error for unreadable, empty, open or degenerate files; warns (UserWarning)\n"
        "about repairs and sizes that suggest the other unit.");
    m.def(
        "clean_mesh",
        [](const Mesh& soup, const std::string& name, double strayShellFraction) {
            CleanOptions o;
            o.strayShellFraction = strayShellFraction;
            validate(o);
            MeshReport r;
            LongCall call;
            Mesh out = cleanMesh(soup, name, o, r, call.warnings());
            call.check();
            return py::make_tuple(out, reportDict(r));
        },
        py::arg("mesh"), py::arg("name") = "mesh", py::arg("stray_shell_fraction") = 0.01,
        "Repair a triangle soup into a closed, outward-wound solid (as load_mesh does). Returns\n"
        "(Mesh, report dict); raises lsgrain.Error naming `name` when it cannot be a solid.");

    m.def(
        "apss_curvatures",
        [](const Mesh& mesh, double filterScale, double sphericalParameter, const py::object& progress) {
            ApssOptions o;
            o.filterScale = filterScale, o.sphericalParameter = sphericalParameter;
            validate(o);
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            const ApssCurvatures c = call.run<ApssCurvatures>([&] { return apssCurvatures(mesh, o, cb); });
            return py::make_tuple(py::array_t<double>(py::ssize_t(c.k1.size()), c.k1.data()),
                                  py::array_t<double>(py::ssize_t(c.k2.size()), c.k2.data()));
        },
        py::arg("mesh"), py::arg("filter_scale") = 10.0, py::arg("spherical_parameter") = 1.0, py::arg("progress") = py::none(),
        "Principal curvatures k1 >= k2 (1/m) of every vertex by APSS (MeshLab's parameters;\n"
        "positive where convex). Returns two float64 arrays (copies); NaN where undefined.\n"
        "progress(p: Progress): p.done of p.total 'vertices'. Releases the GIL; Ctrl-C raises\n"
        "KeyboardInterrupt.\n"
        "Mean curvature as MeshLab shows it: k1 + k2 (2/R on a sphere of radius R).");

}

static void bindShapeRecord(py::module_& m)
{
    py::class_<ShapeRecord>(m, "ShapeRecord", "What lsgrain measures on one particle (a row of `lsgrain shape`).")
        .def_readonly("name", &ShapeRecord::name)
        .def_readonly("source", &ShapeRecord::source)
        .def_readonly("resolution", &ShapeRecord::resolution, "D_eq / voxel as built")
        .def_readonly("voxel_size_m", &ShapeRecord::voxelSize)
        .def_property_readonly("volume_m3", [](const ShapeRecord& r) { return r.mass.volume; })
        .def_property_readonly("mass_kg", [](const ShapeRecord& r) { return r.mass.mass; })
        .def_property_readonly("centroid_m", [](const ShapeRecord& r) { return r.mass.centroid; })
        .def_property_readonly("inertia_kg_m2", [](const ShapeRecord& r) { return r.mass.inertia; },
                               "3x3, about the centroid, world axes")
        .def_property_readonly("principal_moments_kg_m2", [](const ShapeRecord& r) { return r.mass.principalMoments; })
        .def_property_readonly("deq_m", [](const ShapeRecord& r) { return r.indices.deq; })
        .def_property_readonly("L_m", [](const ShapeRecord& r) { return r.indices.L; })
        .def_property_readonly("I_m", [](const ShapeRecord& r) { return r.indices.I; })
        .def_property_readonly("S_m", [](const ShapeRecord& r) { return r.indices.S; })
        .def_property_readonly("flakiness", [](const ShapeRecord& r) { return r.indices.flakiness; }, "F = S/I")
        .def_property_readonly("elongation", [](const ShapeRecord& r) { return r.indices.elongation; }, "E = I/L")
        .def_property_readonly("zingg", [](const ShapeRecord& r) { return r.indices.zingg; })
        .def_property_readonly("alpha_p_deg", [](const ShapeRecord& r) { return r.indices.alphaPDeg; },
                               "angularity alpha_p (Eq. 1), degrees")
        .def_property_readonly("area_m2", [](const ShapeRecord& r) { return r.indices.area; })
        .def_property_readonly("sphericity", [](const ShapeRecord& r) { return r.indices.sphericity; }, "Wadell")
        .def("to_dict", &recordDict, "The fields as a dict, units in the keys.")
        .def("__repr__", [](const ShapeRecord& r) {
            return "<lsgrain.ShapeRecord " + r.name + ": D_eq " + num(r.indices.deq) + " m, alpha_p " +
                   num(r.indices.alphaPDeg) + " deg>";
        });
}

// Mesh and its calls, the ShapeRecord of a measure.
void bindMesh(py::module_& m)
{
    bindMeshClass(m);
    bindMeshCalls(m);
    bindShapeRecord(m);
}

}  // namespace lsgrain::python

PYBIND11_MODULE(lsgrain, m)
{
    namespace py = pybind11;
    m.doc() = "lsgrain: railway-ballast particles as OpenVDB level sets; Firey abrasion; shape measures. SI units.";
    m.attr("__version__") = LSGRAIN_VERSION;
    static py::exception<lsgrain::Error> error(m, "Error", PyExc_RuntimeError);
    error.doc() = "An lsgrain error: one line naming the file and the problem (as the CLI prints it).";
    // A stop the library reports (lsgrain::Interrupted) reaches Python as KeyboardInterrupt: the
    // only stops are Python's own (Ctrl-C, or a callback's exception, which is raised instead).
    static py::exception<lsgrain::Interrupted> interrupted(m, "Interrupted", PyExc_KeyboardInterrupt);
    interrupted.doc() = "A long call stopped on request (a KeyboardInterrupt); the message says what was kept.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const lsgrain::Error& e) {
            error(e.what());
        } catch (const lsgrain::Interrupted& e) {
            interrupted(e.what());
        }
    });
    py::class_<lsgrain::Progress>(m, "Progress",
                                  "Where a long call stands, as its progress callback receives it (lsgrain/progress.h).")
        .def_readonly("stage", &lsgrain::Progress::stage, "'abrasion', 'placing', 'compression', 'shear', 'analysis', 'finished'")
        .def_readonly("item", &lsgrain::Progress::item, "the file stem or the level ('A20.0') worked on; '' for the only one")
        .def_readonly("done", &lsgrain::Progress::done, "how far, in unit")
        .def_readonly("total", &lsgrain::Progress::total, "the end, in unit (0: unknown)")
        .def_readonly("unit", &lsgrain::Progress::unit, "'% mass loss', '% axial strain', 'steps', 'bodies', 'snapshots', 'levels'")
        .def_readonly("remaining_s", &lsgrain::Progress::remainingSeconds, "wall-clock estimate, s (-1: unknown)")
        .def_readonly("text", &lsgrain::Progress::text, "all of it as one line (what the CLI shows)")
        .def("__repr__", [](const lsgrain::Progress& p) { return "<lsgrain.Progress " + p.text + ">"; });
    lsgrain::python::bindMesh(m);
    lsgrain::python::bindGrid(m);
    lsgrain::python::bindAbrasion(m);
    lsgrain::python::bindTriaxial(m);
}
