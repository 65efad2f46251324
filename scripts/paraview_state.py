"""A ParaView view of a triaxial run folder (lsgrain triaxial / lsgrain-liggghts triaxial):
left, the bodies coloured by speed in the walls' outline; middle, the force chains coloured by
|f_n| (analysis/force_chains.pvd after `lsgrain analyze RUN`, else every contact: vtk/contacts.pvd)
in the same outline and camera; right, timeseries.csv as a chart (q/p and eps_v against eps1).
Saves a ParaView state to open in the GUI (File > Load State) and/or a PNG of the three views.

usage: pvpython scripts/paraview_state.py RUN [--state OUT.pvsm] [--png OUT.png] [--time last|first|SECONDS]
  --state: default RUN/vtk/run.pvsm (paths in it are absolute: "Search files under specified
           directory" in Load State relocates a moved folder); --png: 1800x600 (Debian's ParaView
           needs an X server to render: xvfb-run -a -s "-screen 0 1800x600x24 -noreset" pvpython
           --force-offscreen-rendering scripts/paraview_state.py RUN --png run.png)
exit: 0 ok; 2 RUN lacks vtk/bodies.pvd; 3 no PNG or state written; 4 usage.
"""
import argparse
import os
import sys


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="paraview_state.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("run", help="run folder (vtk/, timeseries.csv, analysis/)")
    ap.add_argument("--state", help="ParaView state to write (default RUN/vtk/run.pvsm)")
    ap.add_argument("--png", help="screenshot of the three views")
    ap.add_argument("--time", default="last", help="last (default), first, or a time in s")
    try:
        return ap.parse_args(argv)
    except SystemExit as e:
        sys.exit(0 if e.code == 0 else 4)


def inputs(run):
    """The run folder's files: bodies (required), walls, chains, timeseries (None when absent)."""
    def have(*parts):
        p = os.path.join(run, *parts)
        return p if os.path.isfile(p) else None
    bodies = have("vtk", "bodies.pvd")
    if not bodies:
        sys.stderr.write("paraview_state.py: %s: no vtk/bodies.pvd (a run folder of lsgrain triaxial?)\n" % run)
        sys.exit(2)
    return bodies, have("vtk", "walls.pvd"), have("analysis", "force_chains.pvd") or have("vtk", "contacts.pvd"), have("timeseries.csv")


def set_if(proxy, **props):
    """Sets the properties this ParaView has (names differ a little between versions)."""
    for k, v in props.items():
        try:
            setattr(proxy, k, v)
        except AttributeError:
            pass


def colour(pv, display, view, where, array, preset, title, unit):
    pv.ColorBy(display, (where, array, "Magnitude") if where == "POINTS" else (where, array))
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    display.RescaleTransferFunctionToDataRange(False, True)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    set_if(bar, Title=title, ComponentTitle=unit, TitleColor=[0, 0, 0], LabelColor=[0, 0, 0])


def outline(pv, walls, view):
    d = pv.Show(walls, view)
    pv.ColorBy(d, None)
    d.SetRepresentationType("Wireframe")
    set_if(d, AmbientColor=[0.15, 0.15, 0.15], DiffuseColor=[0.15, 0.15, 0.15], LineWidth=2.0)


def render_view(pv):
    view = pv.CreateView("RenderView")
    set_if(view, UseColorPaletteForBackground=0, Background=[1, 1, 1], OrientationAxesVisibility=1)
    return view


def aim(view, bounds):
    """An oblique view of the specimen (z up, the loading axis)."""
    c = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    view.CameraFocalPoint = c
    view.CameraPosition = [c[0] + 1.6 * size, c[1] - 2.6 * size, c[2] + 1.2 * size]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()


def chart(pv, csv_path, run):
    ts = pv.CSVReader(registrationName="timeseries", FileName=[csv_path])
    view = pv.CreateView("XYChartView")
    d = pv.Show(ts, view)
    set_if(d, AttributeType="Row Data", UseIndexForXAxis=0, XArrayName="eps1",
           SeriesVisibility=["q_over_p_with_walls", "eps_v"])
    set_if(view, ChartTitle=os.path.basename(run.rstrip("/")), BottomAxisTitle="eps1 (axial strain)",
           LeftAxisTitle="q/p (with walls), eps_v", ShowLegend=1)
    return view


def pick_time(pv, which):
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(pv.GetTimeKeeper().TimestepValues or [])
    if not times:
        return 0.0
    t = times[-1] if which == "last" else times[0] if which == "first" else float(which)
    scene.AnimationTime = t
    return t


def main():
    a = parse_args(sys.argv[1:])
    run = os.path.abspath(a.run)
    bodies_pvd, walls_pvd, chains_pvd, csv_path = inputs(run)
    import paraview.simple as pv  # after the checks: usage and a wrong folder need no ParaView

    bodies = pv.PVDReader(registrationName="bodies", FileName=bodies_pvd)
    walls = pv.PVDReader(registrationName="walls", FileName=walls_pvd) if walls_pvd else pv.Outline(registrationName="outline", Input=bodies)
    chains = pv.PVDReader(registrationName="force_chains", FileName=chains_pvd) if chains_pvd else None
    t = pick_time(pv, a.time)

    left = render_view(pv)
    colour(pv, pv.Show(bodies, left), left, "POINTS", "velocity_m_per_s", "Viridis (matplotlib)", "speed", "m/s")
    outline(pv, walls, left)
    views = [left]
    if chains:
        middle = render_view(pv)
        d = pv.Show(chains, middle)
        set_if(d, LineWidth=3.0, RenderLinesAsTubes=1)
        colour(pv, d, middle, "CELLS", "normal_force_N", "Inferno (matplotlib)", "|f_n|", "N")
        outline(pv, walls, middle)
        pv.AddCameraLink(left, middle, "bodies_chains")
        views.append(middle)
    bounds = bodies.GetDataInformation().GetBounds()
    for v in views:
        v.ViewTime = t
        aim(v, bounds)
    if csv_path:
        views.append(chart(pv, csv_path, run))

    layout = pv.CreateLayout("lsgrain run")
    cells = [0]
    for k in range(len(views) - 1):  # equal columns: split the last cell 1/n, 1/(n-1), ...
        layout.SplitHorizontal(cells[-1], 1.0 / (len(views) - k))
        last = cells.pop()
        cells += [2 * last + 1, 2 * last + 2]
    for cell, v in zip(cells, views):
        layout.AssignView(cell, v)
    layout.SetSize(600 * len(views), 600)

    state = a.state or os.path.join(run, "vtk", "run.pvsm")
    pv.SaveState(state)
    written = [state] if os.path.isfile(state) else []
    if a.png:
        pv.SaveScreenshot(a.png, layout, SaveAllViews=1, ImageResolution=[600 * len(views), 600])
        written += [a.png] if os.path.isfile(a.png) else []
    print("paraview_state.py: t = %g s, %d views (%s); wrote %s" % (
        t, len(views), ", ".join(os.path.relpath(p, run) for p in [bodies_pvd, walls_pvd, chains_pvd, csv_path] if p),
        ", ".join(written) or "nothing"))
    sys.stdout.flush()
    return 0 if len(written) == 1 + bool(a.png) else 3


if __name__ == "__main__":
    sys.exit(main())
