# SPDX-License-Identifier: AGPL-3.0-or-later
"""A session started from a segmentation: the phantom of seed 1 rasterized (VTK's polydata stencil) into
one NRRD labelmap (1 = LCA, 2 = RCA, 3 = LV; the arteries win where they touch the LV), then
Session.add_artery(labelmap=, label=) and Session.set_lv(labelmap=, label=)."""
import json
import os

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingStencil import vtkImageStencilToImage, vtkPolyDataToImageStencil

import medialabc
from conftest import expected_segments, read_stl

VOXEL = 0.5  # mm, axis-aligned: the oblique grids are the C++ test's (TestLabelmapPhantom)


def rasterize(folder, truth, path):
    meshes = [read_stl(os.path.join(folder, a["file"])) for a in truth["arteries"]]
    meshes.append(read_stl(os.path.join(folder, truth["lv"]["file"])))
    bounds = np.array([m.GetBounds() for m in meshes])
    lo = np.floor(bounds[:, 0::2].min(axis=0) / VOXEL) * VOXEL - 3 * VOXEL
    dims = (np.ceil((bounds[:, 1::2].max(axis=0) - lo) / VOXEL) + 4).astype(int)
    labels = np.zeros(dims[::-1], np.uint8)  # [k, j, i]
    for label, mesh in [(3, meshes[2]), (1, meshes[0]), (2, meshes[1])]:
        stencil = vtkPolyDataToImageStencil()
        stencil.SetInputData(mesh)
        stencil.SetOutputOrigin(*lo)
        stencil.SetOutputSpacing(VOXEL, VOXEL, VOXEL)
        stencil.SetOutputWholeExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
        inside = vtkImageStencilToImage()
        inside.SetInputConnection(stencil.GetOutputPort())
        inside.SetInsideValue(1)
        inside.SetOutsideValue(0)
        inside.SetOutputScalarTypeToUnsignedChar()
        inside.Update()
        mask = vtk_to_numpy(inside.GetOutput().GetPointData().GetScalars()).reshape(labels.shape)
        labels[mask != 0] = label
    head = ["NRRD0004", "type: uint8", "dimension: 3", "space: left-posterior-superior",
            "sizes: %d %d %d" % tuple(dims),
            "space directions: (%g,0,0) (0,%g,0) (0,0,%g)" % (VOXEL, VOXEL, VOXEL),
            "kinds: domain domain domain", "endian: little", "encoding: raw",
            "space origin: (%r,%r,%r)" % tuple(lo)]
    with open(path, "wb") as f:
        f.write(("\n".join(head) + "\n\n").encode() + labels.tobytes())


@pytest.fixture(scope="module")
def labelmap(phantom, tmp_path_factory):
    folder, truth = phantom
    path = str(tmp_path_factory.mktemp("labelmap") / "seed1.nrrd")
    rasterize(folder, truth, path)
    return path


def test_a_session_from_one_labelmap(phantom, labelmap, tmp_path):
    _, truth = phantom
    s = medialabc.Session()
    for a, artery in enumerate(truth["arteries"]):
        assert s.add_artery(labelmap=labelmap, label=a + 1, roots=[artery["root_click"]]) == a
    s.set_lv(labelmap=labelmap, label="3")
    assert s.GetArteryName(0) == labelmap + "#1"
    s.run()
    for a, artery in enumerate(truth["arteries"]):
        assert s.GetNumberOfSegments(a) == expected_segments(artery), artery["name"]
    s.write_results(str(tmp_path / "out"))
    with open(str(tmp_path / "out" / "summary.json")) as f:
        made = json.load(f)["input_labelmaps"]
    assert sorted(made) == [labelmap + "#%d" % k for k in (1, 2, 3)]
    lv = made[labelmap + "#3"]
    assert lv["file"] == labelmap and lv["label"] == "3" and lv["value"] == 3
    assert lv["voxel_size_mm"] == [VOXEL] * 3 and lv["smoothing_iterations"] == 10 and lv["faces"] > 0


def test_bad_labelmap_arguments(labelmap):
    s = medialabc.Session()
    with pytest.raises(medialabc.MedialABCError, match="no voxel has this label"):
        s.add_artery(labelmap=labelmap, label=9, roots=[(0, 0, 0)])
    with pytest.raises(medialabc.MedialABCError, match="names no segments"):
        s.set_lv(labelmap=labelmap, label="LV")
    with pytest.raises(medialabc.MedialABCError, match="no such file"):
        s.add_artery(labelmap=labelmap + ".missing", label=1)
    with pytest.raises(medialabc.MedialABCError, match="label must be"):
        s.add_artery(labelmap=labelmap, label=None)
    with pytest.raises(medialabc.MedialABCError, match="labelmap must be"):
        s.set_lv(label=3)
    with pytest.raises(medialabc.MedialABCError, match="not both"):
        s.add_artery("lca.stl", labelmap=labelmap, label=1)
    assert s.GetNumberOfArteries() == 0 and not s.HasLVSurface()
