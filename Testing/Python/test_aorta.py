# SPDX-License-Identifier: AGPL-3.0-or-later
"""Session.set_aorta(labelmap=, label=): arteries added from the same labelmap without roots are rooted
at their ostium, where their label touches the aorta's. The labelmap is written here: two tubes (LCA,
RCA) that end in an aortic cylinder, and a cup-shaped myocardium, as a .seg.nrrd with segment names."""
import json
import math
import os

import numpy as np
import pytest

import medialabc

DIMS, SPACING, ORIGIN = (104, 64, 84), (0.5, 0.5, 0.6), (-26.0, -16.0, -16.0)  # LPS mm
TUBE_X, TUBE_TOP, AORTA_Z, AORTA_RADIUS = 16.0, 15.0, 18.0, 4.0


@pytest.fixture(scope="module")
def labelmap(tmp_path_factory):
    k, j, i = np.meshgrid(*[np.arange(n) for n in DIMS[::-1]], indexing="ij")
    x, y, z = ORIGIN[0] + i * SPACING[0], ORIGIN[1] + j * SPACING[1], ORIGIN[2] + k * SPACING[2]
    labels = np.zeros(k.shape, np.uint8)  # [k, j, i]
    r = np.sqrt(x * x + y * y + z * z)
    labels[(r >= 8) & (r <= 13) & (z <= 4)] = 3
    labels[(np.abs(x) <= 22) & (y * y + (z - AORTA_Z) ** 2 <= AORTA_RADIUS ** 2)] = 4
    for value, cx in ((1, TUBE_X), (2, -TUBE_X)):
        labels[((x - cx) ** 2 + y * y <= 4) & (z >= -10) & (z <= TUBE_TOP)] = value
    head = ["NRRD0004", "type: uint8", "dimension: 3", "space: left-posterior-superior",
            "sizes: %d %d %d" % DIMS, "space directions: (%r,0,0) (0,%r,0) (0,0,%r)" % SPACING,
            "kinds: domain domain domain", "endian: little", "encoding: raw", "space origin: (%r,%r,%r)" % ORIGIN]
    for n, name in enumerate(("LCA", "RCA", "Myocardium", "Aorta")):
        head += ["Segment%d_Name:=%s" % (n, name), "Segment%d_LabelValue:=%d" % (n, n + 1), "Segment%d_Layer:=0" % n]
    path = str(tmp_path_factory.mktemp("aorta") / "case.seg.nrrd")
    with open(path, "wb") as f:
        f.write(("\n".join(head) + "\n\n").encode() + labels.tobytes())
    return path


def automatic_root(session, artery):
    p = [0.0, 0.0, 0.0]
    return tuple(p) if session.GetAutomaticRoot(artery, p) else None


def test_roots_at_the_ostia(labelmap, tmp_path):
    s = medialabc.Session()
    assert s.add_artery(labelmap=labelmap, label="LCA") == 0
    s.set_aorta(labelmap=labelmap, label="Aorta")  # before or after the arteries
    assert s.add_artery(labelmap=labelmap, label=2) == 1
    s.set_lv(labelmap=labelmap, label="Myocardium")
    # Where each tube enters the aorta's wall: on its own axis, between the aorta's bottom and the tube's end.
    for a, x in ((0, TUBE_X), (1, -TUBE_X)):
        root = automatic_root(s, a)
        assert root is not None, a
        assert abs(root[0] - x) < 0.5 and abs(root[1]) < 0.5, root
        assert AORTA_Z - AORTA_RADIUS - 1 <= root[2] <= TUBE_TOP + 0.5, root
    s.run()
    for a in (0, 1):
        assert s.GetNumberOfSegments(a) >= 1
    s.write_results(str(tmp_path / "out"))
    with open(str(tmp_path / "out" / "summary.json")) as f:
        made = json.load(f)["input_labelmaps"]
    assert made[labelmap + "#LCA"]["automatic_root"]["aorta_label"] == "Aorta"

    # A root given is used instead: the same axis as from the automatic point given by hand.
    given = medialabc.Session()
    given.add_artery(labelmap=labelmap, label="LCA", roots=[automatic_root(s, 0)])
    given.set_aorta(labelmap=labelmap, label="Aorta")
    given.run()
    assert given.GetNumberOfSegments(0) == s.GetNumberOfSegments(0)


def test_bad_aorta_arguments(labelmap):
    s = medialabc.Session()
    s.add_artery(labelmap=labelmap, label="LCA")
    with pytest.raises(medialabc.MedialABCError, match="label 9 has no voxel"):
        s.set_aorta(labelmap=labelmap, label=9)
    with pytest.raises(medialabc.MedialABCError, match="no segment named 'heart'"):
        s.set_aorta(labelmap=labelmap, label="heart")
    with pytest.raises(medialabc.MedialABCError, match="labelmap must be"):
        s.set_aorta(label="Aorta")
    with pytest.raises(medialabc.MedialABCError, match="label must be"):
        s.set_aorta(labelmap=labelmap)
    assert automatic_root(s, 0) is None
    # The myocardium as an "artery": it does not touch the aorta, so it has no ostium and no root.
    s.set_aorta(labelmap=labelmap, label="Aorta")
    s.add_artery(labelmap=labelmap, label="Myocardium")
    assert automatic_root(s, 1) is None
    with pytest.raises(medialabc.MedialABCError, match="Myocardium"):
        s.run()
