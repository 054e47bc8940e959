# SPDX-License-Identifier: AGPL-3.0-or-later
"""Interactive tuning, as with the module's sliders: a new delta_min re-runs from `shave`, a new theta_max
from `straighten`; the CDT and the graph are never rebuilt, and the results move the expected way."""
import pytest

import medialabc
from conftest import session_on

BEFORE_SHAVE = ["check", "cdt", "graph", "forward", "backward", "outrageous"]


@pytest.fixture(scope="module")
def session(phantom):
    folder, truth = phantom
    return session_on(folder, truth)


def test_first_run_computes_every_stage(session):
    for a in range(session.GetNumberOfArteries()):
        assert session.recomputed(a) == list(medialabc.STAGES)
    assert session.recomputed(-1) == list(medialabc.LV_STAGES)


def test_larger_delta_min_reruns_from_shave_and_never_adds_segments(session):
    arteries = range(session.GetNumberOfArteries())
    before = [session.GetNumberOfSegments(a) for a in arteries]
    larger = 3 * max(session.GetDeltaMinUsed(a) for a in arteries)
    session.logic.SetDeltaMin(larger)
    session.run()
    for a in arteries:
        stages = session.stages(a)
        assert session.recomputed(a)[0] == "shave"
        for s in BEFORE_SHAVE:
            assert not stages[s][1], s
        assert session.GetDeltaMinUsed(a) == larger
        assert session.GetNumberOfSegments(a) <= before[a]
    # The LV tets stay; only their assignment to the new axes is redone.
    assert session.recomputed(-1) == ["segment-lv"]
    assert session.segments()["TerritoryFraction"].sum() == pytest.approx(1.0, abs=1e-9)


def test_smaller_theta_max_reruns_from_straighten_and_never_keeps_more_nodes(session):
    session.logic.SetDeltaMinAuto()
    session.run()
    arteries = range(session.GetNumberOfArteries())
    kept = [session.stages(a)["straighten"][2] for a in arteries]
    theta = [session.GetThetaMaxUsed(a) for a in arteries]
    session.logic.SetThetaMaxPercentile(70)
    session.run()
    for a in arteries:
        assert session.recomputed(a)[0] == "straighten"
        assert not session.stages(a)["cdt"][1] and not session.stages(a)["graph"][1]
        assert not session.stages(a)["shave"][1]
        assert session.GetThetaMaxUsed(a) < theta[a]
        assert session.stages(a)["straighten"][2] <= kept[a]
    # theta_max in degrees, smaller again: still from `straighten`, still no more nodes.
    kept = [session.stages(a)["straighten"][2] for a in arteries]
    session.logic.SetThetaMaxDegrees(0.5 * min(session.GetThetaMaxUsed(a) for a in arteries))
    session.run()
    for a in arteries:
        assert session.recomputed(a)[0] == "straighten"
        assert session.stages(a)["straighten"][2] <= kept[a]


def test_unchanged_parameters_recompute_nothing(session):
    session.run()
    for a in range(session.GetNumberOfArteries()):
        assert session.recomputed(a) == []
    assert session.recomputed(-1) == []
