#!/usr/bin/env python3
"""A ParaView state for an lsgrain run folder (`lsgrain triaxial`, `lsgrain-liggghts triaxial`).

usage: paraview_state.py RUN [--state FILE] [--png FILE] [--time SECONDS]
       paraview_state.py --check STATE --png FILE      (load a saved state, render it)

Writes RUN/vtk/run.pvsm (ParaView 5.11: File > Load State, "Search files under specified
directory" if the run folder moved) with three views:
  left   the bodies coloured by speed |v| (m/s) at their surface points, the walls (or the
         periodic cell) as a wireframe box;
  right  the force chains: one line per contact, branch from centroid to centroid, coloured and
         widened by |f_n| (N), inside the same box;
  bottom the time series against the axial strain eps1 (-): q/p with the walls' stresses, the
         void ratio and the volumetric strain (all dimensionless).
The animation runs over the snapshots of vtk/*.pvd; the state opens at the last one (or --time, s
of simulated time). --png also renders the layout to a PNG (1600 x 1000).
Run it with ParaView's Python (pvpython, or python3 where python3-paraview is installed); without
a display, under `xvfb-run -a`.
"""
import argparse
import os
import sys


def fail(msg):
    print(f"paraview_state.py: {msg}", file=sys.stderr)
    sys.exit(1)


def inputs(run):
    vtk = os.path.join(run, "vtk")
    need = {n: os.path.join(vtk, f"{n}.pvd") for n in ("bodies", "contacts", "walls")}
    need["timeseries"] = os.path.join(run, "timeseries.csv")
    for name, path in need.items():
        if not os.path.isfile(path):
            fail(f"{run}: no {os.path.relpath(path, run)} (not an lsgrain run folder, or a run with vtk output off)")
    return need


def d50(files):
    """D50 (m) from summary.json, else 1 cm."""
    import json

    try:
        with open(os.path.join(os.path.dirname(files["timeseries"]), "summary.json")) as f:
            return float(json.load(f)["D50_m"])
    except (OSError, KeyError, ValueError, TypeError):
        return 0.01


def shear_range(csv_path):
    """The plotted columns and their range over the rows with eps1 > 0 (the shear)."""
    import csv

    want = ("q_over_p_with_walls", "void_ratio", "eps_v")
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    names = [n for n in want if rows and n in rows[0]]
    vals = [float(r[n]) for r in rows if float(r.get("eps1", 0) or 0) > 0 for n in names]
    return names, (min(vals) if vals else 0.0), (max(vals) if vals else 0.0)


def build(files, at_time):
    import paraview.simple as pv

    pv._DisableFirstRenderCameraReset()
    try:
        pv.LoadPalette("WhiteBackground")  # dark text on white
    except Exception:
        pass
    bodies = pv.PVDReader(registrationName="bodies", FileName=files["bodies"])
    speed = pv.Calculator(registrationName="speed", Input=bodies)
    speed.ResultArrayName = "speed_m_per_s"
    speed.Function = "mag(velocity_m_per_s)"
    walls = pv.PVDReader(registrationName="walls", FileName=files["walls"])
    contacts = pv.PVDReader(registrationName="contacts", FileName=files["contacts"])
    # the contact lines share no points: cell to point data is exact; tubes 1-6 D50/50 wide by |f_n|
    chains = pv.Tube(registrationName="force chains", Input=pv.CellDatatoPointData(Input=contacts))
    chains.Scalars = ["POINTS", "normal_force_N"]
    chains.VaryRadius = "By Scalar"
    chains.Radius = d50(files) / 50.0
    chains.RadiusFactor = 6.0
    chains.NumberofSides = 8
    series = pv.CSVReader(registrationName="timeseries", FileName=[files["timeseries"]])

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(bodies.TimestepValues) if bodies.TimestepValues else [0.0]
    t = times[-1] if at_time is None else min(times, key=lambda x: abs(x - at_time))
    scene.AnimationTime = t

    layout = pv.CreateLayout("lsgrain run")
    left = pv.CreateView("RenderView")
    right = pv.CreateView("RenderView")
    chart = pv.CreateView("XYChartView")
    layout.SplitVertical(0, 0.62)
    layout.SplitHorizontal(1, 0.5)
    layout.AssignView(3, left)
    layout.AssignView(4, right)
    layout.AssignView(2, chart)

    def box(view):
        d = pv.Show(walls, view)
        d.SetRepresentationType("Wireframe")
        d.AmbientColor = d.DiffuseColor = [0.1, 0.1, 0.1]
        d.LineWidth = 2.0
        d.ColorArrayName = ["CELLS", ""]
        return d

    def coloured(src, view, assoc, array, preset, title):
        r = pv.Show(src, view)
        pv.ColorBy(r, (assoc, array))
        lut = pv.GetColorTransferFunction(array)
        lut.ApplyPreset(preset, True)
        r.RescaleTransferFunctionToDataRange(True, False)
        r.SetScalarBarVisibility(view, True)
        pv.GetScalarBar(lut, view).Title = title
        box(view)

    coloured(speed, left, "POINTS", "speed_m_per_s", "Viridis (matplotlib)", "speed (m/s)")
    coloured(chains, right, "POINTS", "normal_force_N", "Inferno (matplotlib)", "normal force (N)")

    s = pv.Show(series, chart, "XYChartRepresentation")
    s.UseIndexForXAxis = 0
    s.XArrayName = "eps1"
    names, lo, hi = shear_range(files["timeseries"])
    s.SeriesVisibility = names
    chart.BottomAxisTitle = "axial strain eps1 (-)"
    chart.LeftAxisTitle = "(-)"
    if hi > lo:  # the shear's range: the loose packing's void ratio at eps1 = 0 would flatten it
        chart.LeftAxisUseCustomRange = 1
        chart.LeftAxisRangeMinimum = lo - 0.05 * (hi - lo)
        chart.LeftAxisRangeMaximum = hi + 0.05 * (hi - lo)
    chart.ChartTitle = "time series (timeseries.csv)"

    for view in (left, right):
        view.OrientationAxesVisibility = 1
        view.Background = [1, 1, 1]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        view.CameraPosition = [1.0, -2.2, 1.0]
        view.CameraFocalPoint = [0, 0, 0]
        view.CameraViewUp = [0, 0, 1]
        pv.SetActiveView(view)
        view.ResetCamera(False)
    pv.Render(left)
    pv.Render(right)
    left.CameraPosition = right.CameraPosition
    return layout


def screenshot(layout, png):
    import paraview.simple as pv

    tmp = png + ".tmp.png"
    pv.SaveScreenshot(tmp, layout, ImageResolution=[1600, 1000])
    os.replace(tmp, png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", nargs="?", help="run folder (timeseries.csv, vtk/)")
    ap.add_argument("--state", help="state file to write (default RUN/vtk/run.pvsm)")
    ap.add_argument("--png", help="also render the layout to this PNG")
    ap.add_argument("--time", type=float, help="snapshot to open at, s of simulated time (default the last)")
    ap.add_argument("--check", metavar="STATE", help="load this state and render it (with --png)")
    a = ap.parse_args()
    try:
        import paraview.simple as pv
    except ImportError:
        fail("no ParaView Python here: run it with pvpython (Debian: paraview) or install python3-paraview")
    if a.check:
        if not os.path.isfile(a.check):
            fail(f"{a.check}: no such state file")
        pv.LoadState(a.check)
        layout = pv.GetLayoutByName("lsgrain run")
        if layout is None:
            fail(f"{a.check}: no layout 'lsgrain run' (not written by paraview_state.py)")
        if a.png:
            screenshot(layout, a.png)
        print(f"paraview_state.py: loaded {a.check}")
        for view in pv.GetViews():
            for (name, _), src in sorted(pv.GetSources().items()):
                rep = pv.servermanager.GetRepresentation(src, view)
                if rep is None or not rep.Visibility:
                    continue
                if view.GetXMLName() == "XYChartView":
                    what = f"x {str(rep.XArrayName).strip(chr(39))}, series {' '.join(rep.SeriesVisibility)}"
                else:
                    arr = rep.ColorArrayName[1] or "none"
                    what = f"{str(rep.Representation).strip(chr(39))}, coloured by {arr}"
                print(f"  {view.GetXMLName()}: {name}: {what}")
        return
    if not a.run:
        ap.error("RUN is required (or --check STATE)")
    files = inputs(a.run)
    layout = build(files, a.time)
    state = a.state or os.path.join(a.run, "vtk", "run.pvsm")
    tmp = state + ".tmp"
    pv.SaveState(tmp)
    os.replace(tmp, state)
    print(f"paraview_state.py: wrote {state}")
    if a.png:
        screenshot(layout, a.png)
        print(f"paraview_state.py: rendered {a.png}")


if __name__ == "__main__":
    main()
