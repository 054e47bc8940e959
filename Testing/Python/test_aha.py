# SPDX-License-Identifier: AGPL-3.0-or-later
"""The AHA 17-segment table of a session (Session.aha_table(), the table of `medialabc report`)."""
import os

import numpy as np
import pytest
from vtkmodules.util import numpy_support

import medialabc
from conftest import branch, read_stl, session_on


@pytest.fixture(scope="module")
def session(phantom):
    folder, truth = phantom
    return session_on(folder, truth)


def test_seventeen_segments_partition_the_lv(session):
    table = session.aha_table()
    assert list(table["Segment"]) == list(range(1, 18))
    assert table["Name"][0] == "basal anterior" and table["Name"][16] == "apex"
    assert table["Ring"] == ["basal"] * 6 + ["mid"] * 6 + ["apical"] * 4 + ["apex"]
    volume = table["Volume_mL"] * 1000
    assert volume.sum() == pytest.approx(session.GetLVVolume(), rel=1e-9)
    assert np.all(volume / volume.sum() >= 0.01) and np.all(volume / volume.sum() <= 0.13)
    arteries = sum(v for k, v in table.items() if k.startswith("Artery_"))
    branches = sum(v for k, v in table.items() if k.startswith("Branch_"))
    assert np.allclose(arteries, 1) and np.allclose(branches, 1)
    assert "AtRisk_mL" not in table


def test_lv_tets_carry_the_segments(session):
    tets = session.GetLVTets()
    segment = numpy_support.vtk_to_numpy(tets.GetCellData().GetArray("AHASegment"))
    assert segment.min() == 1 and segment.max() == 17
    assert session.GetLVSurface().GetCellData().GetArray("AHASegment") is not None


def test_an_lad_obstruction_puts_the_apex_at_risk(session, phantom):
    _, truth = phantom
    lad = branch(truth, 0, "LAD")["points"]
    volume, _ = session.query_at_risk([lad[len(lad) // 3]])
    table = session.aha_table()
    assert (table["AtRisk_mL"] * 1000).sum() == pytest.approx(volume, rel=1e-9)
    assert table["AtRiskFraction"][16] > 0.5                      # the apex
    assert table["AtRiskFraction"][3] < 0.05                      # basal inferior: the RCA's
    assert "(LAD)" in table["SupplyingBranch"][16]


def test_without_an_lv_there_is_no_table(phantom):
    folder, truth = phantom
    s = medialabc.Session()
    a = truth["arteries"][0]
    s.add_artery(read_stl(os.path.join(folder, a["file"])), roots=[a["root_click"]])
    s.run()
    with pytest.raises(medialabc.MedialABCError, match="no LV"):
        s.aha_table()
