"""What every plot script of postprocess/ shares: matplotlib without a display, saving a figure as
PNG and PDF under a temporary name renamed into place (no reader sees a half-written plot), and the
cell contours' geometry the capsule and cell-shape plots both need."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the scripts take pyplot from here)
import numpy as np  # noqa: E402


def centroid(x, y):
    """The centroid of the area a closed polygon (vertices x, y in order) encloses."""
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    area = 0.5 * cross.sum()
    return ((x + np.roll(x, -1)) * cross).sum() / (6 * area), ((y + np.roll(y, -1)) * cross).sum() / (6 * area)


def result_groups(h5):
    """The names of a results.h5's top-level entries that hold results: all but /checks, the
    study's verdict (each check a group of attributes)."""
    return [name for name in h5.keys() if name != "checks"]


def last_snapshot(group):
    """The contour group tK of the largest K under an HDF5 group."""
    return group[max((k for k in group.keys() if k[0] == "t" and k[1:].isdigit()), key=lambda k: int(k[1:]))]


def save(figure, directory, stem):
    os.makedirs(directory, exist_ok=True)
    for extension in ("png", "pdf"):
        path = os.path.join(directory, f"{stem}.{extension}")
        try:
            figure.savefig(path + ".part", format=extension, dpi=150, bbox_inches="tight")
            os.replace(path + ".part", path)
        except OSError as error:
            # A full disk or a refused write: nothing half-written stays, and the script fails
            # (rbc-study then ends with exit code 6) naming the file and the system's reason.
            if os.path.exists(path + ".part"):
                os.remove(path + ".part")
            plt.close(figure)
            sys.exit(f"plot: cannot write '{path}': {error.strerror or error}")
    plt.close(figure)
