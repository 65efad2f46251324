// Triaxial runs from Python: triaxial(config, out_dir), their result record, the time series as
// NumPy columns, and analyze(run_dir). Long calls release the GIL and stop on Ctrl-C (a checkpoint
// is written; resume=True continues).
#include "py_support.h"

#include "lsgrain/critical_state.h"
#include "lsgrain/io/csv_columns.h"
#include "lsgrain/micro/analyze_run.h"
#include "lsgrain/progress.h"
#include "lsgrain/study/triaxial_study.h"
#include "lsgrain/study/triaxial_study_config.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsgrain::python {
namespace {

// timeseries.csv as {column: float64 array} (every column is numeric).
py::dict readTimeseries(const std::string& runDir)
{
    checkPath("run_dir", runDir);
    const CsvColumns t = readCsvColumns(runDir + "/timeseries.csv");
    py::dict d;
    for (std::size_t k = 0; k < t.names.size(); ++k)
        d[py::str(t.names[k])] = py::array_t<double>(py::ssize_t(t.values[k].size()), t.values[k].data());
    return d;
}

// A TOML value from a Python scalar or list (configs hold numbers, strings, booleans, lists).
std::string tomlValue(const py::handle& v, const std::string& key)
{
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
    if (py::isinstance<py::float_>(v)) {
        const double x = v.cast<double>();
        if (!std::isfinite(x)) throw Error("config: " + key + ": " + num(x) + " is not a number a config can hold");
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", x);
        std::string t = buf;
        if (t.find_first_of(".e") == std::string::npos) t += ".0";  // a float in TOML
        return t;
    }
    if (py::isinstance<py::str>(v)) {
        std::string out = "\"";
        for (char c : v.cast<std::string>()) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + "\"";
    }
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
        std::string out = "[";
        for (const auto& e : v) out += (out.size() > 1 ? ", " : "") + tomlValue(e, key);
        return out + "]";
    }
    throw Error("config: " + key + ": a " + std::string(py::str(v.get_type().attr("__name__"))) + " is not a config value");
}

// The TOML text of a config dict: {"shapes": {"files": [...], ...}, "contact": {...}, ...}.
std::string tomlText(const py::dict& d)
{
    std::string top, tables;
    for (const auto& [k, v] : d) {
        const std::string key = py::str(k);
        if (!py::isinstance<py::dict>(v)) {
            top += key + " = " + tomlValue(v, key) + "\n";
            continue;
        }
        tables += "[" + key + "]\n";
        for (const auto& [k2, v2] : v.cast<py::dict>()) {
            const std::string key2 = py::str(k2);
            if (py::isinstance<py::dict>(v2)) throw Error("config: " + key + "." + key2 + ": tables nest one level deep");
            tables += key2 + " = " + tomlValue(v2, key + "." + key2) + "\n";
        }
    }
    return top + tables;
}

TriaxialConfig configOf(const py::object& config)
{
    if (py::isinstance<py::dict>(config)) return readTriaxialConfigText(tomlText(config.cast<py::dict>()), "<config dict>");
    if (!py::isinstance<py::str>(config) && !py::hasattr(config, "__fspath__"))
        throw py::type_error("triaxial: config must be a TOML path (str or os.PathLike) or a dict of tables, not " +
                             std::string(py::str(config.get_type().attr("__name__"))));
    const std::string path = py::str(py::module_::import("os").attr("fspath")(config));
    checkPath("config", path);
    return readTriaxialConfig(path);
}

}  // namespace

static void bindTriaxialResult(py::module_& m)
{
    m.attr("CRITICAL_STATE_STRAIN") = kCriticalStateStrain;
    py::class_<TriaxialResult>(m, "TriaxialResult", "What a triaxial run measured (the values of its summary.json). SI; NaN where not reached.")
        .def_readonly("particles", &TriaxialResult::particles)
        .def_readonly("shapes", &TriaxialResult::shapes)
        .def_readonly("d50_m", &TriaxialResult::d50)
        .def_readonly("dt_s", &TriaxialResult::dt)
        .def_property_readonly("stage", [](const TriaxialResult& r) { return lsgrain::stageNumber(r.stage); }, "0 isotropic compression, 1 triaxial shear, 2 done")
        .def_readonly("steps", &TriaxialResult::steps)
        .def_readonly("time_s", &TriaxialResult::time)
        .def_readonly("e0", &TriaxialResult::e0, "void ratio at the end of compression")
        .def_readonly("phi_peak_deg", &TriaxialResult::phiPeakDeg)
        .def_readonly("max_inertial_number", &TriaxialResult::maxInertialNumber)
        .def_readonly("critical_rows", &TriaxialResult::criticalRows, "rows averaged for the critical state (0: not reached)")
        .def_readonly("phi_c_deg", &TriaxialResult::phiCDeg)
        .def_readonly("e_c", &TriaxialResult::eC)
        .def_readonly("q_over_p_c_with_walls", &TriaxialResult::qOverPC, "(q/p)_c of Eq. 7 over every contact, wall contacts included (the stress the walls see)")
        .def("to_dict", [](const TriaxialResult& r) { return py::module_::import("json").attr("loads")(triaxialSummaryJson(r)); },
             "summary.json as a dict (the same keys and values).")
        .def("__repr__", [](const TriaxialResult& r) {
            return "<lsgrain.TriaxialResult " + std::to_string(r.particles) + " particles, step " + std::to_string(r.steps) +
                   ", phi_c " + (r.critical() ? num(r.phiCDeg) + " deg" : std::string("not reached")) + ">";
        });

}

static void bindTriaxialRuns(py::module_& m)
{
    m.def(
        "triaxial",
        [](const py::object& config, const std::string& outDir, bool resume,
           const py::object& progress) {
            checkPath("out_dir", outDir);
            const TriaxialConfig c = configOf(config);
            if (!resume && std::filesystem::exists(outDir + "/checkpoint.bin"))
                throw Error(outDir + ": holds a run already (use resume=True, or another folder)");
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            return call.run<TriaxialResult>([&] {
                TriaxialRun run(c, outDir, resume, cb);
                run.run(cb);
                return run.result();
            });
        },
        py::arg("config"), py::arg("out_dir"), py::arg("resume") = false, py::arg("progress") = py::none(),
        "What `lsgrain triaxial CONFIG --out OUT_DIR` does (docs/triaxial.md): build the specimen,\n"

        "compress, shear; the run folder holds timeseries.csv, summary.json, vtk/, contacts/ and a\n"
        "checkpoint. Returns a TriaxialResult. progress(p: Progress), at most every 0.2 s: p.stage\n"
        "'placing' (bodies), 'compression' (steps), 'shear' (p.done of p.total in '% axial strain').\n"
        "Releases the GIL; Ctrl-C raises KeyboardInterrupt after writing a checkpoint (resume=True\n"
        "continues bit-identically). config: a TOML path, or a dict of its tables ({'shapes':\n"
        "{'files': [...], ...}, 'contact': {...}}; relative paths from the working directory; errors\n"
        "name it '<config dict>').");
    m.def(
        "study_triaxial",
        [](const std::string& config, const std::string& outDir, bool resume,
           const py::object& progress) {
            checkPath("config", config), checkPath("out_dir", outDir);
            const TriaxialStudyConfig c = readTriaxialStudyConfig(config);
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            const TriaxialStudyResult r = call.run<TriaxialStudyResult>([&] { return runTriaxialStudy(c, outDir, resume, cb); });
            py::list rows;
            for (const TableRow& row : r.rows) {
                py::dict d;
                for (const auto& [k, v] : row) d[py::str(k)] = v;
                rows.append(d);
            }
            return rows;
        },
        py::arg("config"), py::arg("out_dir"), py::arg("resume") = false, py::arg("progress") = py::none(),
        "What `lsgrain study triaxial CONFIG --out OUT_DIR` does (docs/study_triaxial.md): abrade the\n"
        "shape set once, run a triaxial test and its analysis per level (OUT_DIR/A20.0/ ...), write\n"
        "levels.csv/json. Returns the table as one dict per level (units in the keys).\n"
        "progress(p: Progress): p.item the level ('A20.0'), p.stage, p.done of p.total in 'levels',\n"
        "p.remaining_s the whole study's. Releases the GIL; Ctrl-C raises\n"
        "KeyboardInterrupt after a checkpoint (resume=True continues).");
}

static void bindRunFiles(py::module_& m)
{
    m.def("read_timeseries", &readTimeseries, py::arg("run_dir"),
          "A run's timeseries.csv as {column: float64 array}, the units in the column names.");
    m.def(
        "analyze",
        [](const std::string& runDir, const std::string& out, bool vtk, const py::object& progress) {
            checkPath("run_dir", runDir), checkPath("out", out);
            AnalyzeOptions o;
            o.out = out, o.vtk = vtk;
            LongCall call;
            const Callbacks cb = call.callbacks(progress);
            const AnalyzeResult r = call.run<AnalyzeResult>([&] { return analyzeRun(runDir, o, cb); });
            py::dict d;
            d["snapshots"] = r.snapshots, d["critical"] = r.critical, d["out"] = r.out;
            return d;
        },
        py::arg("run_dir"), py::arg("out") = "", py::arg("vtk") = true, py::arg("progress") = py::none(),
        "What `lsgrain analyze RUN_DIR` does: the micromechanics of a run's contact snapshots into\n"
        "out (default RUN_DIR/analysis). Returns {'snapshots', 'critical', 'out'}. progress(p: Progress):\n"
        "p.done of p.total 'snapshots'. Releases the GIL; Ctrl-C raises KeyboardInterrupt, nothing written.");
}

// TriaxialResult, the runs (triaxial, study_triaxial), the run folder readers.
void bindTriaxial(py::module_& m)
{
    bindTriaxialResult(m);
    bindTriaxialRuns(m);
    bindRunFiles(m);
}

}  // namespace lsgrain::python
