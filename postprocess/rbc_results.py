"""Reads a study's output folder into Python: results.h5 as nested groups of numpy arrays,
summary.json as a dictionary. The plot scripts read their results through it.

    import sys; sys.path.insert(0, "postprocess")
    import rbc_results
    r = rbc_results.load("results/poiseuille")
    r.study, r.code_version, r.parameters["resolutions"]   # the root attributes of results.h5
    r.summary["provenance"], r.checks                       # summary.json
    r["n020/t1/u_sph"]                                      # a dataset, a numpy array
    r["n020"].attrs                                         # a group's attributes, a dict

Groups are dictionaries (name -> Group or numpy array; a key may be a path "a/b") with their HDF5
attributes in `attrs`: text as str, numbers as numpy scalars or arrays. `load(...)` also works in
a `with` statement, as h5py.File does.
"""
import json
import os

import h5py
import numpy as np


class Group(dict):
    """An HDF5 group: its members by name (a key may be a path "a/b/c"), its attributes in attrs."""

    def __init__(self, attrs=None):
        super().__init__()
        self.attrs = attrs if attrs is not None else {}

    def __getitem__(self, key):
        node = self
        for part in key.strip("/").split("/"):
            node = dict.__getitem__(node, part)
        return node

    def __contains__(self, key):
        try:
            self[key]
        except (KeyError, TypeError):
            return False
        return True

    def __enter__(self):  # as h5py.File: `with rbc_results.load(folder) as f:`
        return self

    def __exit__(self, *exception):
        return False


class Results(Group):
    """A study's output folder: the root group of results.h5, its root attributes as properties,
    and summary.json."""

    def __init__(self, folder, attrs, summary):
        super().__init__(attrs)
        self.folder = folder
        self.summary = summary

    @property
    def study(self):
        return self.attrs.get("study", self.summary.get("study"))

    @property
    def code_version(self):
        return self.attrs.get("code_version", self.summary.get("provenance", {}).get("code_version"))

    @property
    def parameters(self):
        """The parameters the study ran with, by name, typed as summary.json types them."""
        if "parameters" in self.attrs:
            return json.loads(self.attrs["parameters"])
        return self.summary.get("parameters", {})

    @property
    def checks(self):
        """The study's checks: the list summary.json holds (name, run, value, bound, pass, ...)."""
        return self.summary.get("checks", [])


def _attribute(value):
    if isinstance(value, bytes):  # fixed-length text of older files
        return value.decode("utf-8")
    if isinstance(value, np.ndarray) and value.dtype.kind in "SO":
        return [v.decode("utf-8") if isinstance(v, bytes) else v for v in value.tolist()]
    return value


def _attributes(node):
    return {name: _attribute(value) for name, value in node.attrs.items()}


def _read_group(h5_group, group):
    for name, member in h5_group.items():
        if isinstance(member, h5py.Group):
            child = Group(_attributes(member))
            _read_group(member, child)
            group[name] = child
        else:
            data = _attribute(member[()])
            group[name] = data


def read_hdf5(path):
    """Any HDF5 file the studies write (results.h5, a checkpoint, long-run's box.h5) as a Group."""
    with h5py.File(path, "r") as f:
        group = Group(_attributes(f))
        _read_group(f, group)
    return group


def load(folder):
    """The study's results in folder: results.h5 (if there) and summary.json (if there). A folder
    with neither raises FileNotFoundError naming both."""
    h5_path = os.path.join(folder, "results.h5")
    summary_path = os.path.join(folder, "summary.json")
    if not os.path.exists(h5_path) and not os.path.exists(summary_path):
        raise FileNotFoundError(f"{folder}: neither results.h5 nor summary.json (is it a study's output folder?)")
    summary = {}
    if os.path.exists(summary_path):
        with open(summary_path, encoding="utf-8") as f:
            summary = json.load(f)
    if not os.path.exists(h5_path):
        return Results(folder, {}, summary)
    with h5py.File(h5_path, "r") as f:
        results = Results(folder, _attributes(f), summary)
        _read_group(f, results)
    return results
