# SPDX-License-Identifier: AGPL-3.0-or-later
"""Save the session as a 3D Slicer scene, re-open it, query again: the same numbers."""
import os
import xml.etree.ElementTree as ET

import pytest

import medialabc
from conftest import branch, session_on


def test_saved_scene_reopens_with_the_same_answers(phantom, tmp_path):
    folder, truth = phantom
    session = session_on(folder, truth)
    lad = branch(truth, 0, "LAD")["points"]
    obstruction = lad[len(lad) * 3 // 10]
    volume, fraction = session.query_at_risk([obstruction])
    segments = session.segments()
    scene = tmp_path / "scene"
    session.save_scene(scene, [obstruction])

    # What Slicer opens: Scene.mrml naming its models, markups and tables, the parameter node among them.
    root = ET.parse(scene / "Scene.mrml").getroot()
    tags = {e.tag for e in root}
    assert {"Model", "MarkupsFiducial", "Table", "ScriptedModule"} <= tags, tags
    for storage in root.iter():
        name = storage.get("fileName")
        if name:
            assert os.path.isfile(scene / name), name

    reopened, obstructions = medialabc.Session.open_scene(scene)
    assert obstructions.shape == (1, 3)
    assert obstructions[0] == pytest.approx(obstruction, abs=1e-9)
    assert reopened.GetNumberOfSegments() == session.GetNumberOfSegments()
    for key in segments:
        assert reopened.segments()[key] == pytest.approx(segments[key], rel=1e-9, abs=1e-9), key
    v2, f2 = reopened.query_at_risk(obstructions)
    assert v2 == pytest.approx(volume, rel=1e-9)
    assert f2 == pytest.approx(fraction, rel=1e-9)


def test_scene_errors_are_python_exceptions(phantom, tmp_path):
    with pytest.raises(medialabc.MedialABCError, match="nothing: no such scene file"):
        medialabc.Session.open_scene(tmp_path / "nothing")
    empty = medialabc.Session()
    with pytest.raises(medialabc.MedialABCError, match="run the logic"):
        empty.save_scene(tmp_path / "never")
    assert not (tmp_path / "never").exists()
