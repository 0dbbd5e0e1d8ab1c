"""Renders a study's SPH particles beside its finite-element field with ParaView, headless.

    xvfb-run -a pvbatch postprocess/paraview_render.py RESULTS_DIR     (no display: Debian's pvbatch needs X)
    pvbatch postprocess/paraview_render.py RESULTS_DIR                 (with a display)

opens the study's ParaView collections, RESULTS_DIR/vtk/*.pvd: the particles (the finest SPH run, the
last .pvd that is not fem_*) and the FE solution (fem_*.pvd), at their last time, and writes
RESULTS_DIR/plots/paraview.png: the particles as points on the left, the FE field on the right, both
coloured by the magnitude of `velocity` on one colour scale. A study with only one of the two gets
one view. `contraction-flow` writes both (vtk/sph_nNNN.pvd, vtk/fem_contraction.pvd).

Debian 12 packages: paraview, python3-paraview, xvfb. python3-paraview conflicts with libvtk9-dev
(apt removes the build's VTK to install it), so this script runs on a machine that views results,
not on the one that builds rbc-study (docs/architecture.md, Debian pitfalls).
"""
import glob
import os
import sys

from paraview.simple import (AssignViewToLayout, ColorBy, CreateLayout, CreateRenderView, GetColorTransferFunction,
                             PVDReader, Render, ResetCamera, SaveScreenshot, Show)


def last_time(reader):
    times = reader.TimestepValues
    try:
        values = [float(t) for t in times]
    except TypeError:  # a single time comes as a number
        values = [float(times)]
    return values[-1] if values else 0.0


def main(results):
    collections = sorted(glob.glob(os.path.join(results, "vtk", "*.pvd")))
    fem = [c for c in collections if os.path.basename(c).startswith("fem_")]
    sph = [c for c in collections if not os.path.basename(c).startswith("fem_")]
    shown = ([("SPH particles: " + os.path.basename(sph[-1]), sph[-1])] if sph else []) + \
            ([("deal.II: " + os.path.basename(fem[0]), fem[0])] if fem else [])
    if not shown:
        sys.exit(f"no ParaView collections (*.pvd) in {os.path.join(results, 'vtk')}")

    layout = CreateLayout("rbc-study")
    lut = GetColorTransferFunction("velocity")
    views = []
    for k, (title, path) in enumerate(shown):
        reader = PVDReader(FileName=path)
        reader.UpdatePipeline(last_time(reader))
        view = CreateRenderView()
        view.ViewSize = [900, 420]
        view.ViewTime = last_time(reader)
        view.OrientationAxesVisibility = 0
        AssignViewToLayout(view=view, layout=layout, hint=k)
        display = Show(reader, view)
        if "SPH" in title:
            display.SetRepresentationType("Points")
            display.PointSize = 4
        ColorBy(display, ("POINTS", "velocity", "Magnitude"))
        display.SetScalarBarVisibility(view, True)
        view.CameraParallelProjection = 1
        ResetCamera(view)
        views.append((view, reader))
    # One colour scale: the range of the velocity magnitude over everything shown.
    high = 0.0
    for view, reader in views:
        info = reader.PointData["velocity"] if "velocity" in reader.PointData.keys() else None
        if info is not None:
            high = max(high, info.GetRange(-1)[1])
    if high > 0.0:
        lut.RescaleTransferFunction(0.0, high)
    for view, _ in views:
        Render(view)
    os.makedirs(os.path.join(results, "plots"), exist_ok=True)
    path = os.path.join(results, "plots", "paraview.png")
    SaveScreenshot(path + ".part.png", layout, ImageResolution=[900 * len(views), 420])
    os.replace(path + ".part.png", path)  # no reader sees a half-written image
    print(f"ParaView: {', '.join(t for t, _ in shown)} -> {path}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
