# SPDX-License-Identifier: AGPL-3.0-or-later
"""The module's parameter node drives the logic, as in Slicer: thresholds set on the node are the ones the
run uses, and the session's settings go back into a node unchanged."""
import pytest

import medialabc
from conftest import session_on

N = medialabc.vtkMRMLMedialABCParameterNode


def test_the_mrml_layer_is_wrapped():
    # The build always has the MRML layer: its wrapping failing to import is a failure, not a skip.
    assert N is not None and medialabc.vtkMRMLMedialABCSceneIO is not None


def test_node_round_trip_without_a_run():
    s = medialabc.Session()
    s.logic.SetDeltaMin(1.25)
    s.logic.SetThetaMaxDegrees(150)
    s.logic.SetAssignment(medialabc.vtkSlicerMedialABCLogic.AssignmentPaper)
    s.logic.SetPrune(False)
    s.logic.AddNoTerritorySegment(3)
    node = s.parameter_node()
    assert node.GetDeltaMinMode() == N.DeltaMinModeValue and node.GetDeltaMin() == 1.25
    assert node.GetThetaMaxMode() == N.ThetaMaxModeDegrees and node.GetThetaMaxDegrees() == 150
    assert node.GetAssignment() == N.AssignmentPaper
    assert not node.GetPrune() and node.GetRecenter()
    assert tuple(node.GetNoTerritorySegments()) == (3,)
    copy = N()
    copy.CopyContent(node)
    other = medialabc.Session()
    other.apply_parameter_node(copy)
    again = other.parameter_node()
    for getter in ("GetDeltaMinMode", "GetDeltaMin", "GetThetaMaxMode", "GetThetaMaxDegrees", "GetAssignment",
                   "GetPrune", "GetRecenter", "GetRepair", "GetNoTerritorySegments"):
        assert getattr(again, getter)() == getattr(node, getter)(), getter


def test_thresholds_from_the_node_are_the_ones_used(phantom):
    folder, truth = phantom
    s = session_on(folder, truth)
    auto = [s.GetDeltaMinUsed(a) for a in range(s.GetNumberOfArteries())]
    node = N()
    node.SetDeltaMinMode(N.DeltaMinModeValue)
    node.SetDeltaMin(2 * max(auto))
    node.SetThetaMaxMode(N.ThetaMaxModePercentile)
    node.SetThetaMaxPercentile(80)
    s.apply_parameter_node(node)
    s.run()
    for a in range(s.GetNumberOfArteries()):
        assert s.GetDeltaMinUsed(a) == 2 * max(auto)
        assert s.recomputed(a)[0] == "shave"
