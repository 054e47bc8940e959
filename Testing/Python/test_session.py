# SPDX-License-Identifier: AGPL-3.0-or-later
"""A user's session, as 3D Slicer's ScriptedLoadableModuleTest self-tests read: load the sample
phantom, click the roots, apply, and check what the module shows against the phantom's truth."""
import os

import numpy as np
import pytest
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

import medialabc
from conftest import expected_segments, read_stl, run_cli, session_on


@pytest.fixture(scope="module")
def session(phantom):
    folder, truth = phantom
    return session_on(folder, truth)


def test_segments_match_the_truth(phantom, session):
    _, truth = phantom
    for a, artery in enumerate(truth["arteries"]):
        assert session.GetNumberOfSegments(a) == expected_segments(artery), artery["name"]
    assert session.GetNumberOfSegments() == sum(expected_segments(a) for a in truth["arteries"])


def test_territories_partition_the_lv(session):
    table = session.segments()
    assert list(table) == ["SegmentId", "ArteryId", "ParentSegmentId", "Length_mm", "MeanRadius_mm",
                           "ArteryVolume_mm3", "ArteryArea_mm2", "TerritoryVolume_mm3", "TerritoryFraction"]
    assert table["TerritoryFraction"].sum() == pytest.approx(1.0, abs=1e-9)
    assert table["TerritoryVolume_mm3"].sum() == pytest.approx(session.GetLVVolume(), rel=1e-9)
    assert (table["TerritoryVolume_mm3"] >= 0).all()
    assert (table["Length_mm"] > 0).all()


def test_every_output_is_present(session):
    centerline = session.GetCenterline()
    assert centerline.GetNumberOfLines() == session.GetNumberOfSegments()
    for name in ("Radius", "NodeId"):
        assert centerline.GetPointData().GetArray(name) is not None, name
    for name in ("SegmentId", "ParentSegmentId", "ArteryId"):
        assert centerline.GetCellData().GetArray(name) is not None, name
    arteries = session.GetArterySurfaces()
    assert arteries.GetNumberOfCells() > 0
    assert arteries.GetCellData().GetArray("SegmentId") is not None
    assert arteries.GetCellData().GetArray("ArteryId") is not None
    lv = session.GetLVSurface()
    assert lv.GetNumberOfCells() > 0 and lv.GetCellData().GetArray("SegmentId") is not None
    tets = session.GetLVTets()
    assert tets.GetNumberOfCells() > 0
    for name in ("SegmentId", "NodeId", "ArteryId"):
        assert tets.GetCellData().GetArray(name) is not None, name
    assert session.GetSegmentTable().GetNumberOfRows() == session.GetNumberOfSegments()


def test_bulk_results_as_numpy(session):
    for a in range(session.GetNumberOfArteries()):
        axis = session.axis(a)
        n = len(axis["radius"])
        assert axis["positions"].shape == (n, 3) and n > 0
        assert (axis["radius"] > 0).all()
        roots = np.flatnonzero(axis["parent"] < 0)
        assert len(roots) == 1
        # Parents are nodes of the same axis; a segment id belongs to this artery.
        assert axis["parent"].max() < n
        first = session.GetFirstSegmentId(a)
        assert axis["segment"].min() >= first
        assert axis["segment"].max() < first + session.GetNumberOfSegments(a)
        # With delta_min on auto, it is the mean of the delta_i (Appendix A); theta_max the 95th
        # percentile of the log-normal fit of the nodal angles (Appendix B).
        assert session.GetDeltaMinUsed(a) == pytest.approx(session.delta_profile(a).mean(), rel=1e-9)
        angles = session.nodal_angles(a)
        assert len(angles) > 0
        mu, sigma = session.GetLogNormalMu(a), session.GetLogNormalSigma(a)
        assert mu == pytest.approx(np.log(angles).mean(), rel=1e-9)
        assert session.GetThetaMaxUsed(a) == pytest.approx(np.exp(mu + 1.6448536269514722 * sigma), rel=1e-6)


def test_result_folder_is_the_command_line_one(phantom, tmp_path):
    """WriteResults writes what `medialabc run` writes for the same input."""
    folder, truth = phantom
    files = session_on(folder, truth, from_files=True)
    ours = tmp_path / "facade"
    files.write_results(str(ours))
    args = ["run"]
    for a in truth["arteries"]:
        args += ["--artery", os.path.join(folder, a["file"]), "--root", ",".join(repr(float(c)) for c in a["root_click"])]
    args += ["--lv", os.path.join(folder, truth["lv"]["file"]), "--out", str(tmp_path / "cli")]
    cli = run_cli(*args)
    assert cli.returncode == 0, cli.stderr
    for name in ("centerline.vtp", "arteries.vtp", "lv_territories.vtu", "lv_territories.vtp", "segments.tsv",
                 "segments.schema.tsv", "summary.json"):
        assert (ours / name).is_file(), name
    assert (ours / "segments.tsv").read_text() == (tmp_path / "cli" / "segments.tsv").read_text()
    assert (ours / "segments.schema.tsv").read_text() == (tmp_path / "cli" / "segments.schema.tsv").read_text()


def test_static_medial_axis_on_raw_vtk_data(phantom, session):
    """The static function on raw VTK data, as MarkupsToModel offers them: one artery, default parameters."""
    folder, truth = phantom
    roots, centerline = vtkPoints(), vtkPolyData()
    roots.InsertNextPoint(*truth["arteries"][0]["root_click"])
    lca = read_stl(os.path.join(folder, truth["arteries"][0]["file"]))
    assert medialabc.vtkSlicerMedialABCLogic.ComputeMedialAxis(lca, roots, centerline)
    assert centerline.GetNumberOfLines() == session.GetNumberOfSegments(0)
    assert centerline.GetPointData().GetArray("Radius") is not None
    # Bad input: False, not an exception through the wrapping.
    assert not medialabc.vtkSlicerMedialABCLogic.ComputeMedialAxis(vtkPolyData(), roots, centerline)


def test_the_logic_prints_its_state(session):
    text = str(session.logic)
    assert "vtkSlicerMedialABCLogic" in text and "DeltaMin: auto" in text and "HasResults: 1" in text


def test_progress_callback_hears_each_stage_and_can_stop_the_run(phantom):
    folder, truth = phantom
    artery = truth["arteries"][0]
    s = medialabc.Session()
    path = os.path.join(folder, artery["file"])
    s.add_artery(path, name=path, roots=[artery["root_click"]])
    heard = []

    def stop_before_shave(name, stage, fraction):
        heard.append((name, stage, fraction))
        return stage != "shave"

    with pytest.raises(medialabc.MedialABCCancelled, match="shave"):
        s.run(progress=stop_before_shave)
    assert [stage for _, stage, _ in heard] == list(medialabc.STAGES[: medialabc.STAGES.index("shave") + 1])
    assert all(name == path for name, _, _ in heard)
    fractions = [f for _, _, f in heard]
    assert fractions == sorted(fractions) and 0 <= fractions[0] and fractions[-1] < 1
    assert s.GetLastUpdateCancelled()

    again = []
    s.run(progress=lambda name, stage, fraction: again.append(stage))
    assert again == list(medialabc.STAGES[medialabc.STAGES.index("shave"):])  # resumes where it stopped
    assert s.GetNumberOfSegments(0) == expected_segments(artery)
    s.run()  # no observer is left behind: nothing stale, nothing heard
    assert len(again) == len(medialabc.STAGES) - medialabc.STAGES.index("shave")


def test_an_exception_in_the_progress_callback_stops_the_run_and_is_raised(phantom):
    folder, truth = phantom
    artery = truth["arteries"][0]
    s = medialabc.Session()
    s.add_artery(os.path.join(folder, artery["file"]), roots=[artery["root_click"]])
    heard = []

    def fail_at_graph(name, stage, fraction):
        heard.append(stage)
        if stage == "graph":
            raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        s.run(progress=fail_at_graph)
    assert heard == ["check", "cdt", "graph"]
    assert not s.HasResults()
    s.run()
    assert s.GetNumberOfSegments(0) == expected_segments(artery)
