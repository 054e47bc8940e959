# SPDX-License-Identifier: AGPL-3.0-or-later
"""Shared pieces of the scripted module tests: the sample phantom, its truth, a session on it.

CTest sets PYTHONPATH (the build tree's medialabc package), MEDIALABC_PHANTOM_DIR (the phantoms the
`phantoms` fixture makes with medialabc-phantom) and MEDIALABC_BIN_DIR (medialabc, medialabc-phantom).
"""
import json
import os
import subprocess

import pytest
from vtkmodules.vtkIOGeometry import vtkSTLReader

import medialabc


def phantom_dir(seed=1):
    return os.path.join(os.environ.get("MEDIALABC_PHANTOM_DIR", "phantoms"), "seed%d" % seed)


def bin_path(tool):
    return os.path.join(os.environ.get("MEDIALABC_BIN_DIR", "bin"), tool)


def read_stl(path):
    """The mesh as a user reads it in a Python session (LPS mm: STL has no frame tag)."""
    reader = vtkSTLReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def load_truth(folder):
    with open(os.path.join(folder, "truth.json")) as f:
        return json.load(f)


def branch(truth, artery, name):
    return next(b for b in truth["arteries"][artery]["branches"] if b["name"] == name)


def expected_segments(artery_truth):
    """Segments of a true tree: one per branch, plus one wherever a child leaves inside its parent."""
    branches = artery_truth["branches"]
    inside = {(b["parent"], b["parent_point_index"]) for b in branches
              if b["parent"] >= 0 and b["parent_point_index"] < len(branches[b["parent"]]["points"]) - 1}
    return len(branches) + len(inside)


def run_cli(*args):
    return subprocess.run([bin_path("medialabc"), *args], capture_output=True, text=True, timeout=600)


def session_on(folder, truth, from_files=False):
    """Loads the phantom's arteries (STL through vtkSTLReader, or the files themselves) and LV, sets each
    artery's root click from the truth, and runs."""
    s = medialabc.Session()
    for a in truth["arteries"]:
        path = os.path.join(folder, a["file"])
        s.add_artery(path if from_files else read_stl(path), name=path, roots=[a["root_click"]])
    lv = os.path.join(folder, truth["lv"]["file"])
    s.set_lv(lv if from_files else read_stl(lv), name=lv)
    return s.run()


@pytest.fixture(scope="module")
def phantom():
    folder = phantom_dir(1)
    truth = load_truth(folder)
    return folder, truth
