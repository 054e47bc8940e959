# SPDX-License-Identifier: AGPL-3.0-or-later
"""Obstruction points clicked on the LAD (paper Fig. 20): the myocardium at risk downstream."""
import pytest

from conftest import branch, session_on


@pytest.fixture(scope="module")
def session(phantom):
    folder, truth = phantom
    return session_on(folder, truth)


@pytest.fixture(scope="module")
def lad(phantom):
    _, truth = phantom
    return branch(truth, 0, "LAD")["points"]


def test_distal_obstruction_puts_less_at_risk(session, lad):
    proximal, distal = lad[len(lad) * 3 // 10], lad[len(lad) * 7 // 10]
    v_proximal, f_proximal = session.query_at_risk([proximal])
    v_distal, f_distal = session.query_at_risk([distal])
    assert 0 < v_distal < v_proximal
    assert 0 < f_distal < f_proximal < 1
    assert f_proximal == pytest.approx(v_proximal / session.GetLVVolume(), rel=1e-12)
    # Both together: the union is the proximal answer.
    v_both, _ = session.query_at_risk([proximal, distal])
    assert v_both == pytest.approx(v_proximal, rel=1e-12)
    assert session.GetNumberOfObstructions() == 2
    assert session.GetObstructionAtRiskVolume(1) == pytest.approx(v_distal, rel=1e-12)


def test_at_risk_surface_marks_the_territory(session, lad):
    session.query_at_risk([lad[len(lad) // 3]])
    surface = session.GetAtRiskSurface()
    risk = surface.GetCellData().GetArray("AtRisk")
    assert risk is not None and risk.GetNumberOfTuples() == surface.GetNumberOfCells()
    marked = sum(1 for i in range(risk.GetNumberOfTuples()) if risk.GetValue(i))
    assert 0 < marked < surface.GetNumberOfCells()
    tets = session.GetAtRiskTets()
    assert tets.GetCellData().GetArray("AtRisk") is not None


def test_further_downstream_never_puts_more_at_risk(session, lad):
    previous = float("inf")
    for k in range(1, 10):
        volume, _ = session.query_at_risk([lad[k * (len(lad) - 1) // 10]])
        assert volume <= previous + 1e-9
        previous = volume


def test_bifurcation_lesion_next_to_a_diagonal(session, phantom):
    """1 mm down the LAD past D1's take-off: a bifurcation lesion; with D1 more is at risk."""
    import math
    _, truth = phantom
    lad, d1 = branch(truth, 0, "LAD")["points"], branch(truth, 0, "D1")
    at, arc = d1["parent_point_index"], 0.0
    while arc < 1.0:
        arc += math.dist(lad[at], lad[at + 1])
        at += 1
    far = lad[len(lad) * 3 // 10]  # the territory tests' LAD point, clear of every diagonal
    volume, _ = session.query_at_risk([lad[at], far])
    near, clear = session.bifurcations()
    assert near["lesion"] and near["upstream_branch_point_mm"] <= 2.0, near
    assert near["at_risk_volume_with_side_branch_mm3"] > near["at_risk_volume_without_side_branch_mm3"]
    assert near["at_risk_volume_without_side_branch_mm3"] == pytest.approx(near["at_risk_volume_mm3"], rel=1e-12)
    assert not clear["lesion"] and "at_risk_volume_with_side_branch_mm3" not in clear, clear
    assert clear["upstream_branch_point_mm"] > 2.0 and clear["downstream_branch_point_mm"] > 2.0, clear


def test_sensitivity_sweeps_both_thresholds_and_keeps_the_session_results(session, lad):
    point = lad[len(lad) * 3 // 10]
    own, _ = session.query_at_risk([point])
    segments = session.GetNumberOfSegments(0)
    table = session.sensitivity([point])
    assert len(table["Chosen"]) == 25 and table["Chosen"][0] == 1 and table["Chosen"][1:].sum() == 0
    assert table["AtRisk_mm3_1"][0] == pytest.approx(own, rel=1e-12)
    assert sorted(set(table["DeltaMinScale"])) == [0.5, 0.71, 1.0, 1.41, 2.0]
    assert sorted(set(table["ThetaMaxPercentile"])) == [90, 92.5, 95, 97.5, 99]
    assert (table["AtRiskFraction_1"] > 0).all() and (table["AtRiskFraction_1"] < 1).all()
    # The session holds its own results again.
    assert session.GetNumberOfSegments(0) == segments
    assert session.query_at_risk([point])[0] == pytest.approx(own, rel=1e-12)
    with pytest.raises(Exception, match="no obstruction|at least one obstruction"):
        session.sensitivity([])
