# SPDX-License-Identifier: AGPL-3.0-or-later
"""Medial-ABC coronary territory analysis from Python.

``vtkSlicerMedialABCLogic`` is the C++ facade wrapped by VTK's own Python wrapping (as 3D Slicer wraps
its logic classes): VTK objects in and out, ``False`` plus ``GetLastErrorMessage()`` on bad input.
``Session`` is the Pythonic face of the same object: failures raise ``MedialABCError`` (a
``RuntimeError`` whose text is the line ``medialabc run`` prints after ``medialabc: ``), bulk results
come as numpy arrays, and every other method of the logic is reachable through it.

    import medialabc
    s = medialabc.Session()
    lca = s.add_artery("lca.stl", roots=[(x, y, z)])
    s.set_lv("lv.stl")
    s.run(progress=lambda artery, stage, fraction: print(artery, stage))
    s.logic.SetDeltaMin(2.0); s.run()         # re-runs from `shave` only
    volume_mm3, fraction = s.query_at_risk([(x, y, z)])

All coordinates are LPS millimetres (3D Slicer's file convention; a file's SPACE tag is honoured).
"""

import math

from vtkmodules.util import numpy_support as _numpy_support
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkIntArray, vtkPoints

from .vtkSlicerMedialABCModuleLogic import vtkSlicerMedialABCLogic, vtkMRMLMedialABCSceneIO

try:  # built where the MRML layer is
    from .vtkSlicerMedialABCModuleMRML import vtkMRMLMedialABCParameterNode
except ImportError:  # pragma: no cover
    vtkMRMLMedialABCParameterNode = None

__all__ = ["MedialABCError", "MedialABCCancelled", "Session", "vtkSlicerMedialABCLogic",
           "vtkMRMLMedialABCParameterNode", "vtkMRMLMedialABCSceneIO", "STAGES", "LV_STAGES"]

#: The artery stages of docs/DESIGN.md, in pipeline order.
STAGES = tuple(vtkSlicerMedialABCLogic.GetStageName(i) for i in range(vtkSlicerMedialABCLogic.GetNumberOfStages()))
#: The LV's stages (artery index -1).
LV_STAGES = ("check", "tets-lv", "segment-lv")


class MedialABCError(RuntimeError):
    """Bad input: the one-line message of the core (the CLI prints it after ``medialabc: ``)."""


class MedialABCCancelled(MedialABCError):
    """A run stopped by ``Session.cancel()`` or a progress callback returning ``False``."""


_LIMIT_MM = 1e5  # the core's bound on coordinates (kCoordinateLimitMm)


def _iterable(value):
    try:
        iter(value)
    except TypeError:
        return False
    return not isinstance(value, (str, bytes))


def _short(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _point(p, what):
    """(x, y, z) as floats, finite and within the core's bounds; MedialABCError otherwise."""
    try:
        x, y, z = (float(c) for c in p)
    except (TypeError, ValueError):
        raise MedialABCError("a %s point must be (x, y, z) in mm, got %s" % (what, _short(p))) from None
    if not all(abs(c) <= _LIMIT_MM for c in (x, y, z)):  # NaN fails too
        raise MedialABCError("%s point (%r, %r, %r): coordinates must be finite and within +-100000 mm" % (what, x, y, z))
    return x, y, z


def _labelmap_label(surface, labelmap, label):
    """(path, label text) for the logic's ...FromLabelmap methods; MedialABCError when one is missing."""
    if surface is not None:
        raise MedialABCError("give a surface or labelmap= and label=, not both")
    if not isinstance(labelmap, str) or not labelmap:
        raise MedialABCError("labelmap must be a labelmap file path, got %s" % _short(labelmap))
    if isinstance(label, bool) or not isinstance(label, (int, str)) or label == "":
        raise MedialABCError("label must be a label number or a segment name, got %s" % _short(label))
    return labelmap, str(label)


def _points(points, what="obstruction"):
    """A vtkPoints from an iterable of (x, y, z), or the vtkPoints itself."""
    if isinstance(points, vtkPoints):
        return points
    if not _iterable(points):
        raise MedialABCError("%s points must be a list of (x, y, z), got %s" % (what, _short(points)))
    out = vtkPoints()
    out.SetDataTypeToDouble()
    for p in points:
        out.InsertNextPoint(*_point(p, what))
    return out


class Session:
    """One case: artery surfaces with their roots, the LV, thresholds, results and queries.

    Attribute access not defined here goes to the wrapped ``vtkSlicerMedialABCLogic`` (``self.logic``).
    """

    def __init__(self, logic=None):
        self.logic = logic if logic is not None else vtkSlicerMedialABCLogic()

    def __getattr__(self, name):
        return getattr(self.logic, name)

    def _check(self, ok):
        if not ok:
            raise MedialABCError(self.logic.GetLastErrorMessage())

    # Inputs ---------------------------------------------------------------------------------------
    def add_artery(self, surface=None, name=None, roots=(), labelmap=None, label=None):
        """An artery from a mesh file path or a vtkPolyData (LPS mm), or from label `label` (a number
        or a .seg.nrrd segment name) of the labelmap file `labelmap`; returns its index. `roots` (an
        iterable of (x, y, z), or None for none) is checked before the artery is added."""
        if roots is None:
            roots = ()
        if not _iterable(roots):
            raise MedialABCError("roots must be a list of (x, y, z) points, got %s" % _short(roots))
        roots = [_point(r, "root") for r in roots]
        if labelmap is not None or label is not None:
            index = self.logic.AddArteryFromLabelmap(*_labelmap_label(surface, labelmap, label))
        elif surface is None:
            raise MedialABCError("add_artery needs a surface, or labelmap= and label=")
        elif isinstance(surface, str):
            index = self.logic.AddArteryFromFile(surface)
        else:
            index = self.logic.AddArtery(surface, name or "")
        self._check(index >= 0)
        for root in roots:
            self.add_root(index, root)
        return index

    def add_root(self, artery, point):
        x, y, z = _point(point, "root")
        self._check(self.logic.AddRootPoint(artery, x, y, z))

    def set_lv(self, surface=None, name=None, labelmap=None, label=None):
        """The LV myocardium from a mesh file path or a vtkPolyData (LPS mm), or from label `label` of
        the labelmap file `labelmap` (as add_artery)."""
        if labelmap is not None or label is not None:
            self._check(self.logic.SetLVSurfaceFromLabelmap(*_labelmap_label(surface, labelmap, label)))
        elif surface is None:
            raise MedialABCError("set_lv needs a surface, or labelmap= and label=")
        elif isinstance(surface, str):
            self._check(self.logic.SetLVSurfaceFromFile(surface))
        else:
            self._check(self.logic.SetLVSurface(surface, name or "LV"))

    def set_aorta(self, labelmap=None, label=None):
        """The aorta: label `label` (a number or a .seg.nrrd segment name) of the labelmap file
        `labelmap`. Every artery added from the same labelmap, before or after, is then rooted at its
        ostium (where its label touches the aorta's) while it has no root of its own; the logic's
        ``GetAutomaticRoot(artery, point)`` gives that point (LPS mm)."""
        self._check(self.logic.SetAortaFromLabelmap(*_labelmap_label(None, labelmap, label)))

    # Parameters <-> the module's parameter node ----------------------------------------------------
    def apply_parameter_node(self, node):
        """Thresholds, assignment, prune / recenter / repair and no-territory segments from a
        vtkMRMLMedialABCParameterNode (the logic reacts to the node, as in Slicer)."""
        N, logic = type(node), self.logic
        if node.GetDeltaMinMode() == N.DeltaMinModeAuto:
            logic.SetDeltaMinAuto()
        else:
            logic.SetDeltaMin(node.GetDeltaMin())
        if node.GetThetaMaxMode() == N.ThetaMaxModePercentile:
            logic.SetThetaMaxPercentile(node.GetThetaMaxPercentile())
        else:
            logic.SetThetaMaxDegrees(node.GetThetaMaxDegrees())
        logic.SetAssignmentFromString(N.GetAssignmentAsString(node.GetAssignment()).lower())
        logic.SetPrune(node.GetPrune())
        logic.SetRecenter(node.GetRecenter())
        logic.SetRepair(node.GetRepair())
        logic.RemoveAllNoTerritorySegments()
        for segment in node.GetNoTerritorySegments():
            logic.AddNoTerritorySegment(segment)

    def parameter_node(self):
        """A vtkMRMLMedialABCParameterNode holding the session's parameters."""
        if vtkMRMLMedialABCParameterNode is None:
            raise MedialABCError("this build has no MRML layer")
        N, logic = vtkMRMLMedialABCParameterNode, self.logic
        node = N()
        node.SetDeltaMinMode(N.DeltaMinModeAuto if logic.GetDeltaMinAuto() else N.DeltaMinModeValue)
        node.SetDeltaMin(logic.GetDeltaMin())
        node.SetThetaMaxMode(N.ThetaMaxModePercentile if logic.GetThetaMaxIsPercentile() else N.ThetaMaxModeDegrees)
        node.SetThetaMaxPercentile(logic.GetThetaMaxPercentile())
        if not logic.GetThetaMaxIsPercentile():
            node.SetThetaMaxDegrees(logic.GetThetaMaxDegrees())
        node.SetAssignment(N.GetAssignmentFromString(logic.GetAssignmentAsString().capitalize()))
        node.SetPrune(logic.GetPrune())
        node.SetRecenter(logic.GetRecenter())
        node.SetRepair(logic.GetRepair())
        for i in range(logic.GetNumberOfNoTerritorySegments()):
            node.AddNoTerritorySegment(logic.GetNoTerritorySegment(i))
        return node

    # Running --------------------------------------------------------------------------------------
    def run(self, progress=None):
        """Runs the stale stages; raises MedialABCError on bad input, MedialABCCancelled when stopped.

        ``progress(artery, stage, fraction)`` (optional) is called before each stage on this thread:
        the artery's name (``"LV"`` for the LV's stages), the stage's name and the fraction of a full
        run's stages before it. It may return ``False`` to stop the run before that stage (as
        ``cancel()`` does); what ran is kept and the next ``run()`` goes on from there. An exception
        it raises stops the run the same way and is raised from ``run()``.
        """
        observer = None
        raised = []  # an exception of the callback stops the run and is raised from here
        if progress is not None:
            logic = self.logic

            def on_progress(caller, event):
                if raised:
                    return
                artery = logic.GetProgressArtery()
                name = "LV" if artery < 0 else logic.GetArteryName(artery)
                try:
                    if progress(name, logic.GetProgressStage(), logic.GetProgress()) is False:
                        logic.Cancel()
                except BaseException as e:  # noqa: B036 -- KeyboardInterrupt too: it is re-raised below
                    raised.append(e)
                    logic.Cancel()

            observer = logic.AddObserver(vtkCommand.ProgressEvent, on_progress)
        try:
            ok = self.logic.Update()
        finally:
            if observer is not None:
                self.logic.RemoveObserver(observer)
        if raised:
            raise raised[0]
        if not ok and self.logic.GetLastUpdateCancelled():
            raise MedialABCCancelled(self.logic.GetLastErrorMessage())
        self._check(ok)
        return self

    def cancel(self):
        """Stops a run going on (called from a progress callback or another thread) before its next stage."""
        self.logic.Cancel()

    def stages(self, artery):
        """{stage: (milliseconds, recomputed, size)} of the last run; artery -1 is the LV."""
        names = LV_STAGES if artery == -1 else STAGES
        return {
            s: (self.logic.GetStageMilliseconds(artery, s), bool(self.logic.GetStageRecomputed(artery, s)),
                int(self.logic.GetStageSize(artery, s)))
            for s in names
        }

    def recomputed(self, artery):
        """The stages the last run recomputed, in pipeline order."""
        return [s for s, (_, ran, _) in self.stages(artery).items() if ran]

    # Results as numpy -----------------------------------------------------------------------------
    def axis(self, artery):
        """The artery's medial-axis nodes: positions (N, 3) mm, radius (N,) mm, node_id, parent (index
        into the same arrays, -1 at a root) and segment (global SegmentId), all numpy arrays."""
        positions, radius = vtkPoints(), vtkDoubleArray()
        node_id, parent, segment = vtkIntArray(), vtkIntArray(), vtkIntArray()
        if not (self.logic.HasResults() and 0 <= artery < self.logic.GetNumberOfArteries()):
            raise MedialABCError("no results for artery %d: run() has not succeeded" % artery)
        self.logic.GetAxisNodePositions(artery, positions)
        self.logic.GetAxisNodeRadii(artery, radius)
        self.logic.GetAxisNodeIds(artery, node_id)
        self.logic.GetAxisNodeParents(artery, parent)
        self.logic.GetAxisNodeSegments(artery, segment)
        return {
            "positions": _numpy_support.vtk_to_numpy(positions.GetData()).reshape(-1, 3),
            "radius": _numpy_support.vtk_to_numpy(radius),
            "node_id": _numpy_support.vtk_to_numpy(node_id),
            "parent": _numpy_support.vtk_to_numpy(parent),
            "segment": _numpy_support.vtk_to_numpy(segment),
        }

    def delta_profile(self, artery):
        """The delta_i of `shave` (Appendix A, Fig. A1) as a numpy array."""
        a = vtkDoubleArray()
        self._check(self.logic.GetDeltaProfile(artery, a))
        return _numpy_support.vtk_to_numpy(a)

    def nodal_angles(self, artery):
        """The nodal angles (degrees) of `straighten` (Appendix B, Fig. B1) as a numpy array."""
        a = vtkDoubleArray()
        self._check(self.logic.GetNodalAngles(artery, a))
        return _numpy_support.vtk_to_numpy(a)

    def segments(self):
        """segments.tsv as {column: numpy array}."""
        table = self.logic.GetSegmentTable()
        self._check(table is not None)
        return {
            table.GetColumnName(c): _numpy_support.vtk_to_numpy(table.GetColumn(c))
            for c in range(table.GetNumberOfColumns())
        }

    def aha_table(self):
        """The AHA 17-segment table of `medialabc report` (aha17.tsv) as {column: numpy array, or a list of
        str for Name, Ring and SupplyingBranch}: one row per segment 1-17, its volume and the share supplied
        by each artery and main branch; after query_at_risk() also AtRisk_mL and AtRiskFraction."""
        table = self.logic.GetAhaTable()
        self._check(table is not None)
        columns = {}
        for c in range(table.GetNumberOfColumns()):
            column = table.GetColumn(c)
            if column.IsA("vtkStringArray"):
                columns[table.GetColumnName(c)] = [column.GetValue(i) for i in range(column.GetNumberOfValues())]
            else:
                columns[table.GetColumnName(c)] = _numpy_support.vtk_to_numpy(column)
        return columns

    # Obstructions ---------------------------------------------------------------------------------
    def query_at_risk(self, points):
        """Obstruction points (LPS mm); returns (at-risk volume mm^3, fraction of the LV) of their union."""
        self._check(self.logic.Query(_points(points)))
        return self.logic.GetAtRiskVolume(), self.logic.GetAtRiskFraction()

    def bifurcations(self):
        """Per obstruction of the last query_at_risk: a dict with the distances (mm, along the axis) to
        the nearest branch point upstream and downstream (None: none within 50 mm), whether it is a
        bifurcation lesion (a branch point within max(2 mm, the vessel's radius there)) and, if so, the
        at-risk volume (mm^3) with and without that branch point's side branches."""
        logic, out = self.logic, []
        for i in range(logic.GetNumberOfObstructions()):
            up, down = logic.GetObstructionUpstreamBranchPointDistance(i), logic.GetObstructionDownstreamBranchPointDistance(i)
            lesion = bool(logic.GetObstructionIsBifurcationLesion(i))
            entry = {"upstream_branch_point_mm": None if math.isnan(up) else up,
                     "downstream_branch_point_mm": None if math.isnan(down) else down,
                     "lesion": lesion, "at_risk_volume_mm3": logic.GetObstructionAtRiskVolume(i)}
            if lesion:
                entry["at_risk_volume_with_side_branch_mm3"] = logic.GetObstructionAtRiskVolumeWithSideBranch(i)
                entry["at_risk_volume_without_side_branch_mm3"] = logic.GetObstructionAtRiskVolumeWithoutSideBranch(i)
            out.append(entry)
        return out

    def sensitivity(self, points):
        """The myocardium at risk behind each obstruction point (LPS mm) at delta_min x 0.5-2 and the
        theta_max percentile 90-99 (the run's own setting first, Chosen = 1), as {column: numpy array}:
        DeltaMinScale, ThetaMaxPercentile, Chosen, DeltaMin_mm_A, ThetaMax_deg_A, Segments, AtRisk_mm3_K,
        AtRiskFraction_K (K from 1). The session keeps its own results."""
        table = self.logic.ComputeSensitivity(_points(points))
        self._check(table is not None)
        return {
            table.GetColumnName(c): _numpy_support.vtk_to_numpy(table.GetColumn(c)).copy()
            for c in range(table.GetNumberOfColumns())
        }

    def write_results(self, folder, force=False):
        """The result folder of `medialabc run`, written atomically. An existing folder must be empty
        or one MedialABC wrote; with force=True MedialABC's files go into any other folder, whose
        other files stay. A folder holding an input file is never written."""
        self._check(self.logic.WriteResults(str(folder), bool(force)))

    # 3D Slicer scene folders ----------------------------------------------------------------------
    def save_scene(self, folder, obstructions=(), force=False):
        """A 3D Slicer scene folder (Scene.mrml + Data/) of the inputs, parameters, results and, with
        obstructions (LPS mm), the myocardium at risk: what `medialabc run --scene` writes. `force` as
        for write_results."""
        if vtkMRMLMedialABCSceneIO is None:
            raise MedialABCError("this build has no MRML layer")
        io = vtkMRMLMedialABCSceneIO()
        if not io.Save(self.logic, _points(obstructions), str(folder), bool(force)):
            raise MedialABCError(io.GetLastErrorMessage())

    @classmethod
    def open_scene(cls, folder):
        """A new session on a saved scene's inputs and parameters, run (the CDTs are recomputed from
        the stored models); returns (session, obstruction points as an N x 3 numpy array)."""
        if vtkMRMLMedialABCSceneIO is None:
            raise MedialABCError("this build has no MRML layer")
        session, io, points = cls(), vtkMRMLMedialABCSceneIO(), vtkPoints()
        points.SetDataTypeToDouble()
        if not io.Load(str(folder), session.logic, points):
            raise MedialABCError(io.GetLastErrorMessage())
        session.run()
        data = points.GetData()
        return session, (_numpy_support.vtk_to_numpy(data).reshape(-1, 3) if data else _numpy_support.numpy.zeros((0, 3)))
