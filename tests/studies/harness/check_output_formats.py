#!/usr/bin/python3
"""The files of a results folder (a `verify` run's, every study's) read by the tools they are for.

  check_output_formats.py RESULTS

- every tables/*.tex compiles with pdflatex, \\input into a bare article;
- every tables/*.md pipe table has as many cells in each row as in its rule (a `|` in a cell
  written `\\|`, GitHub's escape);
- every results.h5 opens with h5py, its root attributes say the study, the code version and the
  parameters (JSON), and every text attribute in it reads back as str (not bytes);
- every .vtp and .vtu carries its time as field data TimeValue (what VTK's XML readers report),
  and is listed in a .pvd collection of its folder.

Prints each failure, and exits 1 if there is one (or nothing to check).
"""
import json
import pathlib
import re
import subprocess
import sys
import tempfile

import h5py


def markdown_cells(line):
    """The cells of a pipe-table row: split at bars not escaped as \\|."""
    cells = re.split(r"(?<!\\)\|", line.strip())
    return cells[1:-1]


def check_latex(path, failures):
    with tempfile.TemporaryDirectory() as work:
        document = pathlib.Path(work, "table.tex")
        document.write_text("\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\begin{document}\n"
                            "\\input{" + str(path.resolve()) + "}\n\\end{document}\n")
        run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", document.name],
                             cwd=work, capture_output=True, text=True, errors="replace")
        if run.returncode != 0:
            errors = [l for l in run.stdout.splitlines() if l.startswith("!")]
            failures.append(f"{path}: pdflatex fails: {'; '.join(errors[:2]) or run.returncode}")


def check_markdown(path, failures):
    rows = [l for l in path.read_text().splitlines() if l.startswith("|")]
    if len(rows) < 2:
        failures.append(f"{path}: not a pipe table")
        return
    rule = len(markdown_cells(rows[1]))
    for number, row in enumerate(rows, 1):
        if len(markdown_cells(row)) != rule:
            failures.append(f"{path}: row {number} has {len(markdown_cells(row))} cells, the rule {rule}")


def check_hdf5(path, failures):
    with h5py.File(path, "r") as f:
        for key in ("study", "code_version", "parameters", "command", "machine"):
            if key not in f.attrs:
                failures.append(f"{path}: no root attribute '{key}'")
        if "parameters" in f.attrs:
            json.loads(f.attrs["parameters"])
        texts = []

        def visit(name, item):
            for key, value in item.attrs.items():
                if isinstance(value, (bytes, str)):
                    texts.append((f"{name}@{key}", value))

        visit("/", f)
        f.visititems(visit)
        for where, value in texts:
            if not isinstance(value, str):
                failures.append(f"{path}: attribute {where} reads as {type(value).__name__}, not str")


def check_vtk(folder, failures):
    listed = set()
    for pvd in folder.glob("*.pvd"):
        listed.update(re.findall(r'file="([^"]+)"', pvd.read_text()))
    for data in sorted(list(folder.glob("*.vtp")) + list(folder.glob("*.vtu"))):
        with open(data, "rb") as f:
            head = f.read(1 << 16)  # the XML before the (inline, base64) arrays
        if b'Name="TimeValue"' not in head:
            failures.append(f"{data}: no field data TimeValue")
        if data.name not in listed:
            failures.append(f"{data}: in no .pvd of {folder}")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    root = pathlib.Path(sys.argv[1])
    failures = []
    counts = {}
    for kind, pattern, check in (("tex", "**/tables/*.tex", check_latex), ("md", "**/tables/*.md", check_markdown),
                                 ("h5", "**/results.h5", check_hdf5)):
        files = sorted(root.glob(pattern))
        counts[kind] = len(files)
        for path in files:
            check(path, failures)
    folders = sorted({p.parent for p in list(root.glob("**/*.vtp")) + list(root.glob("**/*.vtu"))})
    counts["vtk folders"] = len(folders)
    for folder in folders:
        check_vtk(folder, failures)
    print("check_output_formats: " + ", ".join(f"{n} {kind}" for kind, n in counts.items()))
    for failure in failures:
        print("  " + failure)
    if failures or not all(counts.values()):
        sys.exit(1)


if __name__ == "__main__":
    main()
