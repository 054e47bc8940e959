# SPDX-License-Identifier: AGPL-3.0-or-later
"""Bad input through Python raises a Python exception carrying the line the command line prints."""
import os

import pytest

import medialabc
from conftest import read_stl, run_cli


def cli_error(*args):
    """The one stderr line of a failing `medialabc run`, without its "medialabc: " prefix."""
    result = run_cli(*args)
    assert result.returncode != 0
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("medialabc: ")
    return lines[0][len("medialabc: "):]


def test_root_far_from_the_artery(phantom, tmp_path):
    folder, truth = phantom
    lca = os.path.join(folder, truth["arteries"][0]["file"])
    far = [c + 500.0 for c in truth["arteries"][0]["root_click"]]
    s = medialabc.Session()
    s.add_artery(read_stl(lca), name=lca, roots=[far])
    with pytest.raises(RuntimeError) as raised:
        s.run()
    assert isinstance(raised.value, medialabc.MedialABCError)
    expected = cli_error("run", "--artery", lca, "--root", ",".join(repr(c) for c in far), "--out", str(tmp_path / "out"))
    assert str(raised.value) == expected
    assert "mm from the artery" in expected
    assert not (tmp_path / "out").exists()
    # Nothing half-computed is presented as a result.
    assert not s.HasResults() and s.GetCenterline() is None
    with pytest.raises(medialabc.MedialABCError):
        s.write_results(str(tmp_path / "written"))
    assert not (tmp_path / "written").exists()


def test_file_that_is_not_a_mesh(tmp_path):
    garbage = tmp_path / "garbage.stl"
    garbage.write_text("this is not a mesh\n")
    s = medialabc.Session()
    with pytest.raises(RuntimeError) as raised:
        s.add_artery(str(garbage))
    assert str(raised.value) == cli_error("run", "--artery", str(garbage), "--root", "0,0,0", "--out", str(tmp_path / "out"))


def test_missing_file(tmp_path):
    missing = str(tmp_path / "missing.stl")
    with pytest.raises(RuntimeError) as raised:
        medialabc.Session().add_artery(missing)
    assert str(raised.value) == cli_error("run", "--artery", missing, "--root", "0,0,0", "--out", str(tmp_path / "out"))


def test_open_surface_and_obstruction_far_away(phantom, tmp_path):
    folder, truth = phantom
    # One triangle is not watertight; the message names the surface.
    from vtkmodules.vtkFiltersSources import vtkPlaneSource
    plane = vtkPlaneSource()
    plane.Update()
    s = medialabc.Session()
    s.add_artery(plane.GetOutput(), name="plane.vtp", roots=[(0, 0, 0)])
    with pytest.raises(RuntimeError, match=r"^plane\.vtp: "):
        s.run()
    # Out-of-range thresholds are refused at run time, not silently clamped.
    s = medialabc.Session()
    a = truth["arteries"][0]
    s.add_artery(os.path.join(folder, a["file"]), roots=[a["root_click"]])
    s.logic.SetThetaMaxPercentile(100)
    with pytest.raises(RuntimeError, match="strictly between 0 and 100"):
        s.run()
    s.logic.SetThetaMaxPercentile(95)
    s.run()
    # No LV: no query.
    with pytest.raises(RuntimeError, match="need an LV"):
        s.query_at_risk([a["root_click"]])
