// Firey abrasion from Python: FireyFlow, abrade_to_levels (one particle, in memory) and
// abrade_files (the `lsgrain abrade` batch). Long calls release the GIL and stop on Ctrl-C.
#include "py_support.h"

#include "lsgrain/abrasion/abrade_files.h"
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/abrasion/firey_flow.h"
#include "lsgrain/defaults.h"
#include "lsgrain/mesh/units.h"
#include "lsgrain/study/study_files.h"

#include <pybind11/numpy.h>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <limits>

namespace lsgrain::python {
namespace {

FireyOptions flowOptions(double b, double cfl)
{
    FireyOptions o;
    o.b = b, o.cfl = cfl;
    validate(o);
    return o;
}

}  // namespace

void bindStudy(py::module_& m);

static void bindAbrasionClasses(py::module_& m)
{
    py::class_<FireyFlow>(m, "FireyFlow",
                          "Firey's abrasion law (section 3.1) as Gaussian-curvature flow of a level set. b: the rate\n"
                          "constant, m^3/s (only shape against mass loss matters); times in s. Not thread-safe.")
        .def(py::init([](const Grid& g, double b, double cfl) {
                 return std::make_unique<FireyFlow>(*g.grid, flowOptions(b, cfl));
             }),
             py::arg("grid"), py::arg("b_m3_per_s") = 1.0, py::arg("cfl") = 0.4, "Starts from a deep copy of grid.")
        .def(
            "step",
            [](FireyFlow& f, double maxDt) {
                py::gil_scoped_release release;
                return f.step(maxDt);
            },
            py::arg("max_dt_s") = std::numeric_limits<double>::infinity(), "One explicit step; returns the dt taken, s.")
        .def(
            "advance_to",
            [](FireyFlow& f, double fraction, double tolerance, const py::object& progress) {
                if (!(fraction >= 0 && fraction < 1)) throw Error("advance_to: mass loss " + num(fraction) + " is not in [0, 1)");
                LongCall call;
                const Callbacks cb = call.callbacks(progress);
                call.run<void>([&] { f.advanceTo(fraction, tolerance, cb); });
            },
            py::arg("mass_loss"), py::arg("tolerance") = 1e-4, py::arg("progress") = py::none(),
            "Step until the mass loss (a fraction, 0..1) is reached within tolerance. progress(p: Progress),\n"
            "at most every 0.2 s: p.done of p.total in '% mass loss'. Releases the GIL; Ctrl-C raises\n"
            "KeyboardInterrupt (the flow stays at its last whole step).")
        .def("redistance", &FireyFlow::redistance)
        .def_property_readonly("mass_loss", &FireyFlow::massLoss, "1 - V/V0 (a fraction)")
        .def_property_readonly("time_s", &FireyFlow::time)
        .def_property_readonly("steps", &FireyFlow::steps)
        .def_property_readonly("redistancings", &FireyFlow::redistancings)
        .def_property_readonly("volume_m3", &FireyFlow::volume, "Appendix integral of the current field")
        .def_property_readonly("initial_volume_m3", &FireyFlow::initialVolume)
        .def("snapshot", [](const FireyFlow& f) { return Grid{f.snapshot()}; }, "A deep copy of the current level set.");

    py::class_<AbrasionLevel>(m, "AbrasionLevel", "One mass-loss level of abrade_to_levels.")
        .def_readonly("target_pct", &AbrasionLevel::targetPct)
        .def_readonly("mass_loss_pct", &AbrasionLevel::massLossPct, "measured after redistancing, %")
        .def_readonly("time_s", &AbrasionLevel::time)
        .def_readonly("steps", &AbrasionLevel::steps)
        .def_property_readonly("grid", [](const AbrasionLevel& l) { return Grid{l.grid}; })
        .def("__repr__", [](const AbrasionLevel& l) {
            return "<lsgrain.AbrasionLevel " + levelName(l.targetPct) + ": " + num(l.massLossPct) + " %>";
        });

}

static void bindAbrasionCalls(py::module_& m)
{
    m.def(
        "abrade_to_levels",
        [](const Grid& g, const std::vector<double>& levels, double tolerancePct, double b, double cfl,
           const py::object& progress) {
            AbrasionOptions o;
            o.levelsPct = levels, o.tolerancePct = tolerancePct, o.flow = flowOptions(b, cfl);
            validateLevels(o.levelsPct);
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            return call.run<std::vector<AbrasionLevel>>([&] { return abradeToLevels(*g.grid, o, cb); });
        },
        py::arg("grid"), py::arg("levels_pct") = kDefaultLevelsPct, py::arg("tolerance_pct") = 0.01,
        py::arg("b_m3_per_s") = 1.0, py::arg("cfl") = 0.4, py::arg("progress") = py::none(),
        "Abrade a particle to each mass-loss level (%, increasing, in (0, 100)). Returns the fresh\n"
        "particle (A00.0) then one AbrasionLevel per level, grids named A02.5 etc. progress(p: Progress),\n"
        "if given, at most every 0.2 s: p.stage 'abrasion', p.done of p.total (the last level) in\n"
        "'% mass loss'. Releases the GIL; Ctrl-C raises KeyboardInterrupt.");

    bindStudy(m);

    m.def(
        "abrade_files",
        [](const std::vector<std::string>& inputs, const std::string& outDir, const std::vector<double>& levels,
           int resolution, double voxelSize, const std::string& units, const std::string& meshFormat, bool skipBad,
           const py::object& progress) {
            checkPaths("inputs", inputs), checkPath("out_dir", outDir);
            AbradeFilesOptions o;
            o.abrasion.levelsPct = levels;
            o.particle.resolution = resolution, o.particle.voxelSize = voxelSize;
            o.load.units = parseLengthUnit(units);
            o.meshFormat = meshFormat, o.skipBad = skipBad;
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            const AbradeFilesResult r = call.run<AbradeFilesResult>([&] { return abradeFiles(inputs, outDir, o, cb); });
            py::list rows;
            for (const AbrasionRow& row : r.rows) {
                py::dict d = recordDict(row.shape);
                d["particle"] = row.particle, d["target_pct"] = row.targetPct, d["mass_loss_pct"] = row.massLossPct;
                d["time_s"] = row.time, d["steps"] = row.steps, d["b_m3_per_s"] = row.b;
                rows.append(d);
            }
            py::dict out;
            out["rows"] = rows, out["written"] = r.written, out["skipped"] = r.skipped;
            return out;
        },
        py::arg("inputs"), py::arg("out_dir"), py::arg("levels_pct") = kDefaultLevelsPct,
        py::arg("resolution") = 50, py::arg("voxel_size_m") = 0.0, py::arg("units") = "m", py::arg("mesh_format") = "stl",
        py::arg("skip_bad") = false, py::arg("progress") = py::none(),
        "What `lsgrain abrade` does: every input (mesh or .vdb) abraded to every level and written to\n"
        "out_dir (VDB, one mesh per level, abrasion.csv/json), all or nothing. Returns {'rows': [dict\n"
        "per particle and level], 'written': [stems], 'skipped': ['FILE: problem']}. progress(p: Progress):\n"
        "the abrasion of each file (p.item its stem), and each finished file (p.stage 'finished').\n"
        "Releases the GIL; Ctrl-C raises KeyboardInterrupt and writes nothing.");
}

// FireyFlow and AbrasionLevel, then the calls that abrade.
void bindAbrasion(py::module_& m)
{
    bindAbrasionClasses(m);
    bindAbrasionCalls(m);
}

void bindStudy(py::module_& m)
{
    py::class_<StudyLevel>(m, "StudyLevel", "One level of study_particle: shape, asperity radii and the surface.")
        .def_readonly("target_pct", &StudyLevel::targetPct)
        .def_readonly("mass_loss_pct", &StudyLevel::massLossPct)
        .def_readonly("shape", &StudyLevel::shape, "the ShapeRecord of this level")
        .def_readonly("concave_fraction", &StudyLevel::concaveFraction, "of the vertices with a defined curvature")
        .def_readonly("ra_p10_m", &StudyLevel::raP10)
        .def_readonly("ra_p50_m", &StudyLevel::raP50)
        .def_readonly("ra_p90_m", &StudyLevel::raP90)
        .def_property_readonly("ra_histogram", [](const StudyLevel& l) {
            return py::array_t<double>(py::ssize_t(l.raHistogram.size()), l.raHistogram.data());
        }, "fraction of convex vertices per ra_bin_edges_m() bin (a copy)")
        .def_readonly("surface", &StudyLevel::surface, "the zero iso-surface (Mesh, m)")
        .def_property_readonly("curvature", [](const StudyLevel& l) {
            return py::array_t<double>(py::ssize_t(l.curvature.size()), l.curvature.data());
        }, "k1 + k2 per surface vertex, 1/m (NaN: undefined; a copy)");
    m.def("ra_bin_edges_m", &raBinEdges, "The r_a histogram's bin edges, m (log-spaced, 10 per decade).");

    m.def(
        "study_particle",
        [](const Grid& g, const std::vector<double>& levels, double filterScale, double density, const py::object& progress) {
            StudyOptions o;
            o.abrasion.levelsPct = levels, o.apss.filterScale = filterScale, o.density = density;
            validateLevels(o.abrasion.levelsPct);
            validate(o.apss);
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            ParticleStudy s = call.run<ParticleStudy>([&] { return studyParticle(*g.grid, o, cb); });
            return s.levels;
        },
        py::arg("grid"), py::arg("levels_pct") = kDefaultLevelsPct, py::arg("filter_scale") = 10.0,
        py::arg("density_kg_m3") = kDefaultDensity, py::arg("progress") = py::none(),
        "The shape study of one particle (what `lsgrain study shapes` does per file): abrade to each\n"
        "level and measure the shape and the APSS asperity radii there. Returns [StudyLevel], fresh first.\n"
        "progress(p: Progress) as abrade_to_levels. Releases the GIL; Ctrl-C raises KeyboardInterrupt.");

    m.def(
        "study_shapes",
        [](const std::vector<std::string>& inputs, const std::string& outDir, const std::vector<double>& levels,
           int resolution, const std::string& units, const std::string& grading, const py::object& progress) {
            checkPaths("inputs", inputs), checkPath("out_dir", outDir), checkPath("grading", grading);
            StudyFilesOptions o;
            o.study.abrasion.levelsPct = levels;
            o.particle.resolution = resolution;
            o.load.units = parseLengthUnit(units);
            o.gradingFile = grading;
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            return call.run<StudyFilesResult>([&] { return studyFiles(inputs, outDir, o, cb); }).inputs;
        },
        py::arg("inputs"), py::arg("out_dir"), py::arg("levels_pct") = kDefaultLevelsPct,
        py::arg("resolution") = 50, py::arg("units") = "m", py::arg("grading") = "", py::arg("progress") = py::none(),
        "What `lsgrain study shapes` does: the study tables, meshes and settings.json in out_dir, all\n"
        "or nothing. Returns the files studied (folders expanded). progress(p: Progress) as abrade_files.\n"
        "Releases the GIL; Ctrl-C raises KeyboardInterrupt and writes nothing.");
}

}  // namespace lsgrain::python
