#!/usr/bin/python3
"""The cell in its channel with the flow around it, from a cell study's particle snapshot.

    postprocess/plot_cell_field.py RESULTS_DIR RUN [OUTPUT.png]

reads RESULTS_DIR/vtk/RUN.pvd (a cell study's particle snapshots, written with the VTK library;
RUN is a run's tag, `thesis` or `physiological` in the parachute study) and its membrane
collection RUN_membrane.pvd, takes the last snapshot of each, and draws every particle coloured by
its speed relative to the channel's centreline velocity without the cell (summary.json's
`channel_velocity_m_per_s`), the wall particles grey, the velocity field as arrows on a coarser
grid of the plasma's particles, and the membrane as its closed polyline. Writes OUTPUT.png
(default RESULTS_DIR/plots/RUN_field.png) and the .pdf beside it. Needs Debian's python3-vtk9
(libvtk9-dev brings it) besides matplotlib.
"""
import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from plotting import plt, save
import rbc_results


def last_file(pvd):
    """The file of the largest time in a .pvd collection, and that time."""
    datasets = ElementTree.parse(pvd).getroot().iter("DataSet")
    last = max(datasets, key=lambda d: float(d.get("timestep")))
    return os.path.join(os.path.dirname(pvd), last.get("file")), float(last.get("timestep"))


def read_polydata(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def main(results, run, output):
    data = rbc_results.load(results)
    summary = data.summary
    runs = {r["tag"]: r for r in summary["runs"]}
    if run not in runs:
        sys.exit(f"plot_cell_field: no run '{run}' in {results}/summary.json; runs: {', '.join(runs)}")
    scale = runs[run]["channel_velocity_m_per_s"]
    particles_file, time = last_file(os.path.join(results, "vtk", run + ".pvd"))
    membrane_file, _ = last_file(os.path.join(results, "vtk", run + "_membrane.pvd"))
    particles = read_polydata(particles_file)
    xyz = vtk_to_numpy(particles.GetPoints().GetData())
    velocity = vtk_to_numpy(particles.GetPointData().GetArray("velocity"))
    kind = vtk_to_numpy(particles.GetPointData().GetArray("kind"))
    membrane = vtk_to_numpy(read_polydata(membrane_file).GetPoints().GetData())
    x, y = xyz[:, 0] * 1e6, xyz[:, 1] * 1e6
    speed = np.hypot(velocity[:, 0], velocity[:, 1]) / scale

    figure, axis = plt.subplots(figsize=(10, 3.4))
    wall = kind == 1
    axis.scatter(x[wall], y[wall], s=4, color="0.75", lw=0)
    inside = ~wall
    dots = axis.scatter(x[inside], y[inside], c=speed[inside], s=9, cmap="viridis", vmin=0, vmax=1.0, lw=0)
    plasma = np.flatnonzero(kind == 0)
    arrows = plasma[(np.round(x[plasma] / 1.5) % 2 == 0) & (np.round(y[plasma] / 1.5) % 2 == 0)]
    axis.quiver(x[arrows], y[arrows], velocity[arrows, 0] / scale, velocity[arrows, 1] / scale, color="white",
                scale=14, width=0.0022, alpha=0.85)
    mx, my = membrane[:, 0] * 1e6, membrane[:, 1] * 1e6
    axis.plot(np.append(mx, mx[0]), np.append(my, my[0]), "-", color="crimson", lw=1.6)
    axis.set_aspect("equal")
    axis.set_xlabel("x [um]")
    axis.set_ylabel("y [um]")
    axis.set_title(f"{summary['study']}, {run}: the cell at t = {time * 1e3:g} ms; speed / the centreline's "
                   f"without the cell ({scale * 1e3:.2f} mm/s)", fontsize=9)
    figure.colorbar(dots, ax=axis, shrink=0.8, label="|v| / U_max")
    stem = os.path.splitext(output)[0]
    save(figure, os.path.dirname(stem), os.path.basename(stem))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    results_dir, run_tag = sys.argv[1], sys.argv[2]
    main(results_dir, run_tag,
         sys.argv[3] if len(sys.argv) == 4 else os.path.join(results_dir, "plots", run_tag + "_field.png"))
