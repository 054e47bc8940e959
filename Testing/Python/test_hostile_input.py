# SPDX-License-Identifier: AGPL-3.0-or-later
"""A careless or hostile Python user (issue 12): extreme numbers, NaN, bad point lists, output folders
that hold a user's files. What could kill the interpreter runs in a child interpreter, so that a crash
is a failing test with its signal, not a lost pytest run."""
import hashlib
import math
import os
import subprocess
import sys
import textwrap

import pytest

import medialabc


def child(code, phantom_folder, cwd):
    """Runs `code` in a fresh interpreter (with `medialabc`, `folder`, `truth` and `session_on` ready);
    returns its stdout. A signal or a non-zero exit fails the test with what the child printed."""
    prelude = textwrap.dedent("""
        import json, math, os, sys
        import medialabc
        from conftest import load_truth, session_on
        folder = sys.argv[1]
        truth = load_truth(folder)
    """)
    result = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code), phantom_folder],
                            capture_output=True, text=True, timeout=600, cwd=cwd, env=os.environ.copy())
    assert result.returncode == 0, "child interpreter exited with %d (a negative number is a signal)\n%s\n%s" % (
        result.returncode, result.stdout, result.stderr)
    return result.stdout


def test_delta_min_above_every_delta_keeps_the_trunks(phantom, tmp_path):
    folder, _ = phantom
    out = child("""
        s = session_on(folder, truth, from_files=True)
        for d in (1e6, 1e308):
            s.logic.SetDeltaMin(d)
            s.run()
            segments = s.segments()
            print(len(segments["SegmentId"]), sorted(set(segments["ArteryId"].tolist())))
            assert abs(segments["TerritoryFraction"].sum() - 1) < 1e-9
    """, folder, tmp_path)
    assert out.split("\n")[:2] == ["2 [0, 1]", "2 [0, 1]"], out


def test_nan_and_huge_numbers_are_errors_not_crashes(phantom, tmp_path):
    folder, _ = phantom
    out = child("""
        a = truth["arteries"][0]
        lca = os.path.join(folder, a["file"])
        for roots in ([(math.nan, 0, 0)], [(math.inf, 0, 0)], [(1e308, 1e308, 1e308)], [(1e6, 0, 0)], [(1, 2)],
                      [None], 5, "1,2,3"):
            s = medialabc.Session()
            try:
                s.add_artery(lca, roots=roots)
                print("accepted", roots)
            except medialabc.MedialABCError as e:
                assert str(e) and s.logic.GetNumberOfArteries() == 0, (roots, str(e))
        # The logic itself (what Slicer's Python calls) refuses the same points.
        s = medialabc.Session()
        k = s.add_artery(lca)
        for p in ((math.nan, 0, 0), (0, math.inf, 0), (1e308, 0, 0)):
            assert not s.logic.AddRootPoint(k, *p) and "finite" in s.logic.GetLastErrorMessage()
        # roots=None is no root: the run says so
        s = medialabc.Session()
        s.add_artery(lca, roots=None)
        try:
            s.run()
            print("ran without a root")
        except medialabc.MedialABCError as e:
            assert "no root" in str(e), str(e)
        s = session_on(folder, truth, from_files=True)
        for q in ([(math.nan, 0, 0)], [(0, 0, math.inf)], [(1e308, 0, 0)], None, [(1, 2)]):
            try:
                print("query answered", q, s.query_at_risk(q))
            except medialabc.MedialABCError as e:
                assert str(e), q
        for setter, value in (("SetDeltaMin", math.nan), ("SetDeltaMin", math.inf), ("SetThetaMaxDegrees", math.nan),
                              ("SetThetaMaxDegrees", 1000.0), ("SetThetaMaxPercentile", math.nan)):
            getattr(s.logic, setter)(value)
            try:
                s.run()
                print("ran with", setter, value)
            except medialabc.MedialABCError as e:
                assert str(e), (setter, value)
            s.logic.SetDeltaMinAuto(); s.logic.SetThetaMaxPercentile(95)
        s.logic.SetThetaMaxPercentile(99.99999999999999)
        s.run()
        assert 0 < s.logic.GetThetaMaxUsed(0) <= 180, s.logic.GetThetaMaxUsed(0)
        print("done")
    """, folder, tmp_path)
    assert out.strip() == "done", out


def test_accessors_before_a_run_say_why():
    s = medialabc.Session()
    for call in (s.segments, lambda: s.delta_profile(0), lambda: s.nodal_angles(0), lambda: s.axis(0)):
        with pytest.raises(medialabc.MedialABCError) as raised:
            call()
        assert "run" in str(raised.value), str(raised.value)


def digest(folder):
    h = hashlib.sha256()
    for base, _, files in sorted(os.walk(folder)):
        for f in sorted(files):
            h.update(f.encode())
            with open(os.path.join(base, f), "rb") as data:
                h.update(data.read())
    return h.hexdigest()


def test_outputs_never_cost_a_users_file(phantom, tmp_path):
    folder, truth = phantom
    inputs = tmp_path / "inputs"
    inputs.mkdir()
    for a in truth["arteries"]:
        os.symlink(os.path.join(folder, a["file"]), inputs / a["file"])
    os.symlink(os.path.join(folder, truth["lv"]["file"]), inputs / truth["lv"]["file"])
    s = medialabc.Session()
    for a in truth["arteries"]:
        s.add_artery(str(inputs / a["file"]), roots=[a["root_click"]])
    s.set_lv(str(inputs / truth["lv"]["file"]))
    s.run()
    before = digest(inputs)
    for write in (s.write_results, s.save_scene):
        with pytest.raises(medialabc.MedialABCError, match="holds the input"):
            write(str(inputs))
        with pytest.raises(medialabc.MedialABCError, match="holds the input"):
            write(str(tmp_path), force=True)
    assert digest(inputs) == before
    notes = tmp_path / "notes.txt"
    notes.write_text("mine")
    for write in (s.write_results, s.save_scene):
        with pytest.raises(medialabc.MedialABCError, match="not a folder"):
            write(str(notes), force=True)
    assert notes.read_text() == "mine"
    for write, marker in ((s.write_results, "summary.json"), (s.save_scene, "Scene.mrml")):
        theirs = tmp_path / ("theirs-" + marker)
        theirs.mkdir()
        (theirs / "keep.txt").write_text("keep")
        with pytest.raises(medialabc.MedialABCError, match="not a MedialABC output folder"):
            write(str(theirs))
        assert os.listdir(theirs) == ["keep.txt"]
        write(str(theirs), force=True)
        assert (theirs / marker).exists() and (theirs / "keep.txt").read_text() == "keep"
    # MedialABC's own folder is replaced without being asked, twice
    s.write_results(str(tmp_path / "result"))
    s.write_results(str(tmp_path / "result"))
    assert (tmp_path / "result" / "lv_territories.vtu").exists()
    assert not [n for n in os.listdir(tmp_path) if ".partial-" in n or ".old-" in n]
