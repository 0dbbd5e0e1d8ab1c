"""What every plot script of postprocess/ shares: matplotlib without a display, and saving a figure
as PNG and PDF under a temporary name renamed into place (no reader sees a half-written plot)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the scripts take pyplot from here)


def save(figure, directory, stem):
    os.makedirs(directory, exist_ok=True)
    for extension in ("png", "pdf"):
        path = os.path.join(directory, f"{stem}.{extension}")
        figure.savefig(path + ".part", format=extension, dpi=150, bbox_inches="tight")
        os.replace(path + ".part", path)
    plt.close(figure)
