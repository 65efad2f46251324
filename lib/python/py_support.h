// Shared pieces of the Python module (docs/python.md): how long calls run, how warnings and
// progress reach Python, and the one grid type the bindings pass around.
//
// Long calls (advance_to, abrade_to_levels, study_particle, abrade_files, study_shapes,
// measure_files, apss_curvatures, triaxial, study_triaxial, analyze) run on a worker thread with the GIL released.
// The calling thread wakes every 50 ms, takes the GIL and runs Python's signal handlers: Ctrl-C
// (KeyboardInterrupt) or an exception from a progress callback asks the work to stop through the
// library's stop flag (lsgrain/progress.h), and is raised once the work has ended (it leaves no
// partial files: the library's batch rule). Warnings go to Python's `warnings` module; progress
// to one callback, progress(p: lsgrain.Progress), at most every 0.2 s.
#pragma once
#include "lsgrain/error.h"
#include "lsgrain/progress.h"
#include "lsgrain/shape/shape_record.h"

#include <pybind11/pybind11.h>

#include <openvdb/openvdb.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace lsgrain::python {

namespace py = pybind11;

/// A level-set grid in Python (lsgrain.Grid): shared, never copied behind the user's back.
struct Grid {
    openvdb::FloatGrid::Ptr grid;
};

/// The state one long call shares between its worker thread and Python.
class LongCall {
public:
    /// True once Python asked to stop (Ctrl-C, or an exception in a callback).
    bool stopping() const { return stop_.load(); }
    std::function<bool()> stopFlag() const { return [this] { return stopping(); }; }

    /// Runs `f` (a Python call) under the GIL from any thread; an exception stops the work.
    void call(const std::function<void()>& f)
    {
        if (stopping()) return;
        py::gil_scoped_acquire gil;
        try {
            f();
        } catch (py::error_already_set& e) {
            keep(std::move(e));
        }
    }
    /// Warnings as Python UserWarnings (an error if the user's filters make them errors).
    WarningSink warnings()
    {
        return [this](const std::string& m) {
            call([&] {
                if (PyErr_WarnEx(PyExc_UserWarning, m.c_str(), 1) != 0) throw py::error_already_set();
            });
        };
    }

    /// The library's callbacks for this call: warnings, a stop on Ctrl-C, and `progress` (None, or
    /// a callable taking an lsgrain.Progress) at most every 0.2 s or when the stage or item
    /// changes, and once per finished item (stage "finished"). `progress` must outlive the call (it is the binding's argument).
    Callbacks callbacks(const py::object& progress)
    {
        Callbacks cb;
        cb.warn = warnings();
        cb.stop = stopFlag();
        if (progress.is_none()) return cb;
        const py::object* fn = &progress;  // never copied off the GIL
        cb.progress = [this, fn](const Progress& p) {
            call([&] {
                const auto now = std::chrono::steady_clock::now();
                const std::string where = p.item + "\n" + p.stage;
                if (now - last_ < std::chrono::milliseconds(200) && where == lastWhere_) return;
                last_ = now, lastWhere_ = where;
                (*fn)(p);
            });
        };
        cb.itemDone = [this, fn](const std::string& item) {
            call([&] { (*fn)(Progress{"finished", item, 0, 0, "", -1, item + ": finished"}); });
        };
        return cb;
    }

    /// Raises what a callback or warning raised during a call made on this thread (no run()).
    void check()
    {
        if (!error_) return;
        py::error_already_set e = std::move(*error_);
        error_.reset();
        throw e;
    }

    /// Runs work() on a worker thread with the GIL released (see the header comment).
    template <class R>
    R run(const std::function<R()>& work)
    {
        std::packaged_task<R()> task(work);
        std::future<R> result = task.get_future();
        {
            py::gil_scoped_release release;
            std::thread worker(std::move(task));
            while (result.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
                py::gil_scoped_acquire gil;
                if (!stopping() && PyErr_CheckSignals() != 0) keep(py::error_already_set());
            }
            worker.join();
        }
        check();  // KeyboardInterrupt or the callback's exception, not the library's Interrupted
        return result.get();  // the work's own exception (lsgrain.Error) or its value
    }

private:
    void keep(py::error_already_set&& e)  // with the GIL held
    {
        if (!error_) error_.emplace(std::move(e));
        stop_ = true;
    }
    std::atomic<bool> stop_{false};
    std::optional<py::error_already_set> error_;
    std::chrono::steady_clock::time_point last_{};  // the last progress call, and its item and stage (under the GIL)
    std::string lastWhere_;
};

/// Raises ValueError naming the argument when a path holds a NUL byte: C++ would read the shorter
/// path before it (Python's own open() refuses such a path the same way).
inline void checkPath(const char* arg, const std::string& path)
{
    if (path.find('\0') != std::string::npos) throw py::value_error(std::string(arg) + ": path holds a NUL byte");
}
inline void checkPaths(const char* arg, const std::vector<std::string>& paths)
{
    for (const auto& p : paths) checkPath(arg, p);
}

/// A shape record's fields as a dict, units in the keys (module.cpp).
py::dict recordDict(const lsgrain::ShapeRecord& r);

void bindMesh(py::module_& m);
void bindGrid(py::module_& m);
void bindAbrasion(py::module_& m);
void bindTriaxial(py::module_& m);

}  // namespace lsgrain::python
