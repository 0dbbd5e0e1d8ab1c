"""The Python reader of postprocess/rbc_results.py against h5py and json read directly: for every
study folder under the folder given (a `verify` run's), every group, dataset and attribute of
results.h5 and every entry of summary.json come back unchanged, the text as str, and the root
attributes (study, code version, parameters) agree with summary.json. Exit 1 naming the first
differences; 0 if none."""
import json
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "postprocess"))
import rbc_results  # noqa: E402

problems = []


def same_value(a, b):
    if isinstance(b, bytes):
        b = b.decode("utf-8")
    if isinstance(b, np.ndarray) and b.dtype.kind in "SO":
        b = [v.decode("utf-8") if isinstance(v, bytes) else v for v in b.tolist()]
    if isinstance(b, (str, list)):
        return a == b and type(a) is type(b)
    return np.array_equal(np.asarray(a), np.asarray(b), equal_nan=np.asarray(b).dtype.kind == "f")


def compare(where, h5_node, group):
    if set(group.keys()) != set(h5_node.keys()):
        problems.append(f"{where}: members {sorted(group.keys())} against h5py's {sorted(h5_node.keys())}")
        return
    if set(group.attrs) != set(h5_node.attrs):
        problems.append(f"{where}: attributes {sorted(group.attrs)} against h5py's {sorted(h5_node.attrs)}")
    for name, value in h5_node.attrs.items():
        if name in group.attrs and not same_value(group.attrs[name], value):
            problems.append(f"{where}: attribute {name} = {group.attrs[name]!r} against h5py's {value!r}")
    for name, member in h5_node.items():
        path = f"{where}/{name}"
        read = group[name]
        if isinstance(member, h5py.Group):
            if not isinstance(read, rbc_results.Group):
                problems.append(f"{path}: a {type(read).__name__}, not a group")
            else:
                compare(path, member, read)
        elif not same_value(read, member[()]):
            problems.append(f"{path}: the values differ from h5py's")


def main(root):
    folders = sorted(d for d in os.listdir(root)
                     if os.path.exists(os.path.join(root, d, "summary.json")))
    if not folders:
        sys.exit(f"test_rbc_results: no study folder under {root}")
    read_files = 0
    for d in folders:
        folder = os.path.join(root, d)
        results = rbc_results.load(folder)
        with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
        if results.summary != summary:
            problems.append(f"{folder}/summary.json: the dictionary differs from json's")
        if results.checks != summary.get("checks", []):
            problems.append(f"{folder}: checks differ from summary.json's")
        h5_path = os.path.join(folder, "results.h5")
        if not os.path.exists(h5_path):
            continue
        read_files += 1
        with h5py.File(h5_path, "r") as f:
            compare(h5_path, f, results)
        if results.study != summary["study"]:
            problems.append(f"{folder}: study {results.study!r} against summary.json's {summary['study']!r}")
        if results.code_version != summary["provenance"]["code_version"]:
            problems.append(f"{folder}: code version {results.code_version!r} against summary.json's")
        if results.parameters != summary["parameters"]:
            problems.append(f"{folder}: the parameters of results.h5 differ from summary.json's")
        # A path reaches what the nested keys reach.
        for name, member in results.items():
            if isinstance(member, rbc_results.Group):
                for inner in member:
                    if results[f"{name}/{inner}"] is not member[inner]:
                        problems.append(f"{folder}: results['{name}/{inner}'] is not results['{name}']['{inner}']")
                break
    if read_files == 0:
        problems.append(f"{root}: no results.h5 in any study folder")
    for p in problems[:20]:
        print(p)
    print(f"test_rbc_results: {len(folders)} folders, {read_files} results.h5 files, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
