# SPDX-License-Identifier: AGPL-3.0-or-later
"""The 3D Slicer CLI module MedialABCTerritories, driven the way Slicer drives it.

usage: test_slicer_cli.py {xml|prepare|phantom|bad_input|labelmap} BIN_DIR WORK_DIR

  xml        --xml is well-formed, uses only elements Slicer's parser knows, and every parameter has
             a name, a label and a flag, longflag or index (return parameters: output, none of them).
  prepare    makes the phantom (medialabc-phantom --seed 1) and turns its STL meshes into LPS .vtp
             files tagged SPACE=LPS, as Slicer writes a CLI's temporary model files.
  phantom    runs the module with Slicer's arguments (--flag value, RAS points) and compares it with
             `medialabc run` and `medialabc query` on the same files.
  bad_input  missing model, mesh defects (empty, open, NaN, two components, self-intersecting, non-manifold),
             root far from the artery, ...: non-zero exit, one stderr line, no output.
  labelmap   a labelmap volume input (a .seg.nrrd in RAS written here: two tubes, a cup-shaped
             myocardium, an aorta) with the artery and LV labels: the same results as the module given
             the meshes `medialabc mesh` makes of those labels, in LPS; roots at the ostia with the
             aorta's label; and its bad input.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

MODULE = "MedialABCTerritories"

# Every element name used in Slicer's own ExecutionModelTour.xml (SlicerExecutionModel's tour of the
# parameter vocabulary, /work/shared/slicer/ExecutionModelTour.xml), copied here so that the test
# does not depend on that file.
TOUR_ELEMENTS = {
    "acknowledgements", "boolean", "category", "channel", "constraints", "contributor", "default",
    "description", "directory", "documentation-url", "double", "element", "executable", "file", "flag",
    "float", "float-vector", "geometry", "image", "index", "integer", "integer-vector", "label",
    "license", "longflag", "maximum", "measurement", "minimum", "name", "parameters", "point",
    "pointfile", "region", "step", "string", "string-enumeration", "string-vector", "table", "title",
    "transform", "version",
}

# Elements that are parameters (children of <parameters> other than its label and description).
PARAMETER_TAGS = {
    "integer", "float", "double", "string", "boolean", "integer-vector", "float-vector", "double-vector",
    "string-vector", "integer-enumeration", "float-enumeration", "double-enumeration", "string-enumeration",
    "file", "directory", "image", "geometry", "transform", "point", "pointfile", "region", "table",
    "measurement",
}
# Types Slicer can return through --returnparameterfile (simple types, not files or nodes).
RETURN_TAGS = {
    "integer", "float", "double", "string", "boolean", "integer-vector", "float-vector", "double-vector",
    "string-vector", "integer-enumeration", "float-enumeration", "double-enumeration", "string-enumeration",
}

# Attributes SlicerExecutionModel's ModuleDescriptionParser accepts on the tags we use (it refuses the
# whole description on any other): restated from ModuleDescriptionParser.cxx.
ALLOWED_ATTRIBUTES = {
    "geometry": {"multiple", "aggregate", "type", "fileExtensions"},
    "image": {"multiple", "type", "fileExtensions", "reference", "hidden"},
    "point": {"multiple", "coordinateSystem"},
    "table": {"multiple", "hidden", "reference", "type", "fileExtensions"},
    "string-enumeration": {"hidden"},
    "boolean": {"hidden"},
    "double": {"multiple"},
    "parameters": {"advanced"},
}
IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def run(cmd, **kwargs):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kwargs)


def describe(bin_dir):
    p = run([os.path.join(bin_dir, MODULE), "--xml"])
    if p.returncode != 0:
        raise SystemExit("--xml: exit status %d: %s" % (p.returncode, p.stderr.strip()))
    return ET.fromstring(p.stdout)


def parameters_of(root):
    for group in root.findall("parameters"):
        for element in group:
            if element.tag in PARAMETER_TAGS:
                yield element


def is_return_parameter(element):
    return (element.findtext("channel", "").strip() == "output" and element.find("flag") is None
            and element.find("longflag") is None and element.find("index") is None)


def test_xml(bin_dir, work):
    root = describe(bin_dir)
    check(root.tag == "executable", "outermost element is <%s>, not <executable>" % root.tag)
    unknown = sorted({e.tag for e in root.iter()} - TOUR_ELEMENTS)
    check(not unknown, "elements Slicer's parser does not know: %s" % unknown)
    for tag in ("title", "category", "description", "version", "contributor", "license", "acknowledgements"):
        check((root.findtext(tag) or "").strip(), "<%s> is missing or empty" % tag)

    names, flags = set(), set()
    for e in root.iter():
        extra = set(e.attrib) - ALLOWED_ATTRIBUTES.get(e.tag, set())
        check(not extra, "<%s> has attributes Slicer's parser refuses: %s" % (e.tag, sorted(extra)))
        if e.tag == "point":
            check(e.get("coordinateSystem") in ("ras", "lps", "ijk"), "point with no valid coordinateSystem")
        if e.tag == "geometry":
            check(e.get("type") in (None, "model", "fiberbundle"), "geometry type %r" % e.get("type"))
        if e.tag == "table":
            check(e.get("type") in (None, "color"), "table type %r (the parser takes only color)" % e.get("type"))
    for group in root.findall("parameters"):
        check((group.findtext("label") or "").strip(), "a <parameters> group without a label")
    for p in parameters_of(root):
        name = (p.findtext("name") or "").strip()
        check(IDENTIFIER.match(name), "parameter <%s> without a valid <name>: %r" % (p.tag, name))
        check(name not in names, "parameter name %r used twice" % name)
        names.add(name)
        check((p.findtext("label") or "").strip(), "parameter %r has no <label>" % name)
        check((p.findtext("description") or "").strip(), "parameter %r has no <description>" % name)
        flag, longflag, index = p.findtext("flag"), p.findtext("longflag"), p.findtext("index")
        if is_return_parameter(p):
            check(p.tag in RETURN_TAGS, "return parameter %r is a <%s>, not a simple type" % (name, p.tag))
            continue
        check(flag or longflag or index, "parameter %r has no flag, longflag or index" % name)
        check(not (index and (flag or longflag)), "parameter %r has both an index and a flag" % name)
        if flag:
            check(len(flag.strip().lstrip("-")) == 1, "flag of %r is not one character" % name)
        if longflag:
            lf = longflag.strip().lstrip("-")
            check(IDENTIFIER.match(lf), "longflag %r of %r is not an identifier" % (lf, name))
            check(lf not in flags, "longflag %r used twice" % lf)
            flags.add(lf)
        channel = p.findtext("channel")
        if p.tag in ("geometry", "table", "image", "file", "transform"):
            check(channel in ("input", "output"), "parameter %r has no input/output channel" % name)
        if p.tag == "string-enumeration":
            elements = [x.text for x in p.findall("element")]
            check(p.findtext("default") in elements, "default of %r is not one of its elements" % name)

    by_name = {(p.findtext("name") or "").strip(): p for p in parameters_of(root)}

    def expect(name, tag, channel=None, **attributes):
        p = by_name.get(name)
        if not check(p is not None, "no parameter %r" % name):
            return
        check(p.tag == tag, "%r is a <%s>, not a <%s>" % (name, p.tag, tag))
        if channel:
            check(p.findtext("channel") == channel, "%r channel is %r, not %r" % (name, p.findtext("channel"), channel))
        for key, value in attributes.items():
            check(p.get(key) == value, "%r: %s=%r, not %r" % (name, key, p.get(key), value))

    for name in ("artery1", "artery2", "lv"):
        expect(name, "geometry", "input", type="model")
    expect("labelmap", "image", "input", type="label")
    for name in ("artery1Label", "artery2Label", "lvLabel", "aortaLabel"):
        expect(name, "string")
    for name in ("root1", "root2", "obstruction"):
        expect(name, "point", multiple="true", coordinateSystem="ras")
    expect("deltaMin", "double")
    expect("thetaMaxPercentile", "double")
    check((by_name.get("thetaMaxPercentile") is None) or by_name["thetaMaxPercentile"].findtext("default") == "95",
          "thetaMaxPercentile default is not 95")
    expect("assignment", "string-enumeration")
    for name in ("centerline", "arteryTerritories", "lvTerritories", "atRisk"):
        expect(name, "geometry", "output", type="model")
    expect("segmentTable", "table", "output", fileExtensions=".tsv")
    for name in ("atRiskVolumeMl", "atRiskFraction"):
        expect(name, "double", "output")
        check(name in by_name and is_return_parameter(by_name[name]), "%r is not a return parameter" % name)


def read_vtp(path):
    import vtk
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write_vtp(poly, path, space):
    import vtk
    tag = vtk.vtkStringArray()
    tag.SetName("SPACE")
    tag.InsertNextValue(space)
    poly.GetFieldData().AddArray(tag)
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    writer.SetDataModeToAppended()
    if writer.Write() != 1:
        raise SystemExit("could not write " + path)


def test_prepare(bin_dir, work):
    import vtk
    shutil.rmtree(work, ignore_errors=True)
    phantom = os.path.join(work, "phantom")
    p = run([os.path.join(bin_dir, "medialabc-phantom"), "--seed", "1", "--out", phantom])
    if p.returncode != 0:
        raise SystemExit("medialabc-phantom: " + p.stderr.strip())
    for name in ("lca", "rca", "lv"):
        reader = vtk.vtkSTLReader()
        reader.SetFileName(os.path.join(phantom, name + ".stl"))
        reader.Update()
        poly = reader.GetOutput()
        write_vtp(poly, os.path.join(work, name + ".vtp"), "LPS")  # the phantom is LPS
        # the same mesh as a file tagged RAS (Slicer can save models either way)
        turned = vtk.vtkPolyData()
        turned.DeepCopy(poly)
        points = turned.GetPoints()
        for i in range(points.GetNumberOfPoints()):
            x, y, z = points.GetPoint(i)
            points.SetPoint(i, -x, -y, z)
        write_vtp(turned, os.path.join(work, name + "_ras.vtp"), "RAS")


def truth_points(work):
    t = json.load(open(os.path.join(work, "phantom", "truth.json")))
    arteries = {a["name"]: a for a in t["arteries"]}
    lad = [b for b in arteries["LCA"]["branches"] if b["name"] == "LAD"][0]
    return arteries["LCA"]["root_click"], arteries["RCA"]["root_click"], lad["points"][int(0.3 * (len(lad["points"]) - 1))]


def lps(p):
    return ",".join(repr(float(v)) for v in p)


def ras(p):  # Slicer passes RAS points: negate x and y of the LPS truth
    return ",".join(repr(float(v)) for v in (-p[0], -p[1], p[2]))


def read_tsv(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    return rows[0], rows[1:]


def close(a, b, rel=1e-6):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-12


def module_args(work, out, obstruction_ras, roots_ras):
    return ["--artery1", os.path.join(work, "lca.vtp"), "--root1", roots_ras[0],
            "--artery2", os.path.join(work, "rca.vtp"), "--root2", roots_ras[1],
            "--lv", os.path.join(work, "lv.vtp"),
            "--deltaMin", "0", "--thetaMaxPercentile", "95", "--assignment", "nearest",
            "--obstruction", obstruction_ras,
            "--centerline", os.path.join(out, "centerline.vtp"),
            "--arteryTerritories", os.path.join(out, "arteries.vtp"),
            "--lvTerritories", os.path.join(out, "lv_territories.vtp"),
            "--atRisk", os.path.join(out, "at_risk.vtp"),
            "--segmentTable", os.path.join(out, "segments.tsv"),
            "--returnparameterfile", os.path.join(out, "return.txt")]


def test_phantom(bin_dir, work):
    lca_root, rca_root, obstruction = truth_points(work)
    batch, query = os.path.join(work, "batch"), os.path.join(work, "query")
    shutil.rmtree(batch, ignore_errors=True)
    shutil.rmtree(query, ignore_errors=True)
    p = run([os.path.join(bin_dir, "medialabc"), "run", "--artery", os.path.join(work, "lca.vtp"), "--root", lps(lca_root),
             "--artery", os.path.join(work, "rca.vtp"), "--root", lps(rca_root), "--lv", os.path.join(work, "lv.vtp"),
             "--out", batch])
    if p.returncode != 0:
        raise SystemExit("medialabc run: " + p.stderr.strip())
    p = run([os.path.join(bin_dir, "medialabc"), "query", "--result", batch, "--obstruction", lps(obstruction)])
    if p.returncode != 0:
        raise SystemExit("medialabc query: " + p.stderr.strip())
    queried = json.loads(p.stdout)
    answer = queried["union"]

    out = os.path.join(work, "module")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    p = run([os.path.join(bin_dir, MODULE)] + module_args(work, out, ras(obstruction), (ras(lca_root), ras(rca_root))))
    if not check(p.returncode == 0, "module run: exit status %d: %s" % (p.returncode, p.stderr.strip())):
        return
    check(p.stderr.strip() == "", "module run wrote to stderr: %r" % p.stderr)

    # progress as Slicer parses it
    out_text = p.stdout
    start = re.search(r"<filter-start>\s*<filter-name>(.*?)</filter-name>\s*<filter-comment>(.*?)</filter-comment>\s*"
                      r"</filter-start>", out_text)
    check(start and start.group(1) == MODULE, "no <filter-start> naming %s in stdout" % MODULE)
    progress = [float(v) for v in re.findall(r"<filter-progress>(.*?)</filter-progress>", out_text)]
    check(len(progress) >= 2, "fewer than two <filter-progress> lines")
    check(all(0.0 <= v <= 1.0 for v in progress), "progress outside 0..1: %s" % progress)
    check(progress == sorted(progress), "progress goes back: %s" % progress)
    check(progress and progress[-1] == 1.0, "last progress is not 1: %s" % progress)
    end = re.search(r"<filter-end>\s*<filter-name>(.*?)</filter-name>\s*<filter-time>(.*?)</filter-time>\s*</filter-end>",
                    out_text)
    check(end and end.group(1) == MODULE and float(end.group(2)) >= 0, "no <filter-end> with name and time")
    check(not start or not end or start.start() < out_text.index("<filter-progress>") < end.start(),
          "filter-start, progress, filter-end out of order")

    # outputs: every file, LPS-tagged, with active scalars for Slicer to colour them
    expected = {"centerline.vtp": ("point", "Radius"), "arteries.vtp": ("cell", "SegmentId"),
                "lv_territories.vtp": ("cell", "SegmentId"), "at_risk.vtp": ("cell", "AtRisk")}
    for name, (where, scalars) in expected.items():
        path = os.path.join(out, name)
        if not check(os.path.isfile(path), "output %s missing" % name):
            continue
        poly = read_vtp(path)
        space = poly.GetFieldData().GetAbstractArray("SPACE")
        check(space is not None and space.GetValue(0) == "LPS", "%s is not tagged SPACE=LPS" % name)
        data = poly.GetPointData() if where == "point" else poly.GetCellData()
        active = data.GetScalars()
        check(active is not None and active.GetName() == scalars, "%s: active %s scalars are not %s" % (name, where, scalars))
    check(sorted(os.listdir(out)) == sorted(list(expected) + ["segments.tsv", "segments.schema.tsv", "return.txt"]),
          "output folder holds %s" % sorted(os.listdir(out)))

    # same geometry, same frame as medialabc run
    for name in ("centerline.vtp", "arteries.vtp", "lv_territories.vtp"):
        ours, theirs = read_vtp(os.path.join(out, name)), read_vtp(os.path.join(batch, name))
        same = ours.GetNumberOfPoints() == theirs.GetNumberOfPoints() and ours.GetNumberOfCells() == theirs.GetNumberOfCells()
        if check(same, "%s: %d points / %d cells, medialabc run has %d / %d" % (
                name, ours.GetNumberOfPoints(), ours.GetNumberOfCells(), theirs.GetNumberOfPoints(), theirs.GetNumberOfCells())):
            worst = max(math.dist(ours.GetPoint(i), theirs.GetPoint(i)) for i in range(ours.GetNumberOfPoints()))
            check(worst < 1e-6, "%s: points differ from medialabc run's by up to %g mm" % (name, worst))
            a = ours.GetCellData().GetArray("SegmentId")
            b = theirs.GetCellData().GetArray("SegmentId")
            check(all(a.GetValue(i) == b.GetValue(i) for i in range(a.GetNumberOfTuples())),
                  "%s: SegmentId differs from medialabc run's" % name)

    # the segment table is medialabc run's segments.tsv
    header, rows = read_tsv(os.path.join(out, "segments.tsv"))
    header_b, rows_b = read_tsv(os.path.join(batch, "segments.tsv"))
    check(header == header_b, "segment table header %s, medialabc run has %s" % (header, header_b))
    check(len(rows) == len(rows_b) and len(rows) > 0, "segment table has %d rows, medialabc run %d" % (len(rows), len(rows_b)))
    for r, rb in zip(rows, rows_b):
        for column, x, y in zip(header, r, rb):
            if column in ("SegmentId", "ArteryId", "ParentSegmentId"):
                check(x == y, "segment %s: %s %s vs %s" % (r[0], column, x, y))
            else:
                check(close(float(x), float(y)), "segment %s: %s %s vs %s" % (r[0], column, x, y))
    check(open(os.path.join(out, "segments.schema.tsv")).read() == open(os.path.join(batch, "segments.schema.tsv")).read(),
          "segments.schema.tsv differs from medialabc run's")

    # return parameters: `name = value`, exactly the return parameters of --xml
    values = {}
    for line in open(os.path.join(out, "return.txt")):
        m = re.match(r"^(\w+) = (\S+)$", line.strip())
        if check(m, "return parameter line %r is not 'name = value'" % line):
            values[m.group(1)] = m.group(2) == "true" if m.group(2) in ("true", "false") else float(m.group(2))
    declared = {(p.findtext("name") or "").strip() for p in parameters_of(describe(bin_dir)) if is_return_parameter(p)}
    check(set(values) == declared, "return parameters %s, --xml declares %s" % (sorted(values), sorted(declared)))
    summary = json.load(open(os.path.join(batch, "summary.json")))
    check(answer["at_risk_volume_mm3"] > 0, "medialabc query finds nothing at risk")
    check(close(values.get("atRiskVolumeMl", -1), answer["at_risk_volume_mm3"] / 1000.0),
          "at-risk volume %s mL, medialabc query says %s mm3" % (values.get("atRiskVolumeMl"), answer["at_risk_volume_mm3"]))
    check(close(values.get("atRiskFraction", -1), answer["at_risk_fraction"]),
          "at-risk fraction %s, medialabc query says %s" % (values.get("atRiskFraction"), answer["at_risk_fraction"]))
    check(close(values.get("lvVolumeMl", -1), summary["lv"]["volume_mm3"] / 1000.0), "LV volume differs from summary.json")
    # bifurcation lesions: as medialabc query reports them for the first such obstruction
    lesions = [o["bifurcation"] for o in queried["obstructions"] if o["bifurcation"]["lesion"]]
    check(values.get("bifurcationLesion") is bool(lesions), "bifurcationLesion %s, medialabc query: %s" % (values.get("bifurcationLesion"), bool(lesions)))
    if lesions:
        check(close(values.get("atRiskWithSideBranchMl", -1), lesions[0]["at_risk_volume_with_side_branch_mm3"] / 1000.0),
              "at risk with the side branch differs from medialabc query")
        check(close(values.get("atRiskWithoutSideBranchMl", -1), lesions[0]["at_risk_volume_without_side_branch_mm3"] / 1000.0),
              "at risk without the side branch differs from medialabc query")
    else:
        check(values.get("atRiskWithSideBranchMl") == 0 and values.get("atRiskWithoutSideBranchMl") == 0,
              "no bifurcation lesion, yet side-branch volumes are given")

    # models tagged SPACE=RAS are turned to LPS: the same table
    tagged = os.path.join(work, "module-ras")
    shutil.rmtree(tagged, ignore_errors=True)
    os.makedirs(tagged)
    args = module_args(work, tagged, ras(obstruction), (ras(lca_root), ras(rca_root)))
    for k, v in enumerate(args):
        if v.startswith(work) and v.endswith(("lca.vtp", "rca.vtp", "lv.vtp")):
            args[k] = v[:-4] + "_ras.vtp"
    p = run([os.path.join(bin_dir, MODULE)] + args)
    if check(p.returncode == 0, "run on RAS-tagged models: exit status %d: %s" % (p.returncode, p.stderr.strip())):
        check(read_tsv(os.path.join(tagged, "segments.tsv")) == read_tsv(os.path.join(out, "segments.tsv")),
              "RAS-tagged models give another segment table")
        check(open(os.path.join(tagged, "return.txt")).read() == open(os.path.join(out, "return.txt")).read(),
              "RAS-tagged models give other return parameters")

    # the at-risk model: some but not all faces, all in the segments downstream of the obstruction
    risk_poly = read_vtp(os.path.join(out, "at_risk.vtp"))
    risk = risk_poly.GetCellData().GetArray("AtRisk")
    segment = risk_poly.GetCellData().GetArray("SegmentId")
    flagged = [i for i in range(risk.GetNumberOfTuples()) if risk.GetValue(i) == 1]
    check(set(risk.GetValue(i) for i in range(risk.GetNumberOfTuples())) <= {0, 1}, "AtRisk is not 0/1")
    check(0 < len(flagged) < risk.GetNumberOfTuples(), "%d of %d faces at risk" % (len(flagged), risk.GetNumberOfTuples()))
    downstream = set(answer["downstream_segments"])
    outside = {segment.GetValue(i) for i in flagged} - downstream
    check(not outside, "faces at risk in segments %s, not downstream of the obstruction %s" % (sorted(outside), sorted(downstream)))


def defective_models(work, lca_path):
    """LPS .vtp files with the defects real meshes have, made from the phantom's LCA."""
    import numpy as np
    import vtk
    from vtk.util import numpy_support as ns
    lca = read_vtp(lca_path)
    paths = {k: os.path.join(work, "defect-%s.vtp" % k) for k in ["empty", "open", "nan", "two", "selfx", "nonmanifold"]}
    open(paths["empty"], "w").close()

    def polydata(points, triangles):
        poly = vtk.vtkPolyData()
        pts = vtk.vtkPoints()
        for p in points:
            pts.InsertNextPoint(*p)
        cells = vtk.vtkCellArray()
        for t in triangles:
            cells.InsertNextCell(3, t)
        poly.SetPoints(pts)
        poly.SetPolys(cells)
        return poly

    write_vtp(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]), paths["open"], "LPS")
    nan = vtk.vtkPolyData()
    nan.DeepCopy(lca)
    nan.GetPoints().SetPoint(7, float("nan"), 0.0, 0.0)
    write_vtp(nan, paths["nan"], "LPS")
    shifted = vtk.vtkTransformPolyDataFilter()
    move = vtk.vtkTransform()
    move.Translate(200, 0, 0)
    shifted.SetTransform(move)
    shifted.SetInputData(lca)
    append = vtk.vtkAppendPolyData()
    append.AddInputData(lca)
    append.AddInputConnection(shifted.GetOutputPort())
    append.Update()
    write_vtp(append.GetOutput(), paths["two"], "LPS")
    normals = vtk.vtkPolyDataNormals()  # one vertex pushed through the opposite wall
    normals.SetInputData(lca)
    normals.ComputePointNormalsOn()
    normals.SplittingOff()
    normals.Update()
    selfx = vtk.vtkPolyData()
    selfx.DeepCopy(normals.GetOutput())
    n = ns.vtk_to_numpy(selfx.GetPointData().GetNormals())
    p = ns.vtk_to_numpy(selfx.GetPoints().GetData())
    p[100] -= 6.0 * n[100]
    selfx.GetPoints().Modified()
    write_vtp(selfx, paths["selfx"], "LPS")
    write_vtp(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0, -1, 0), (0, 0, -1)],
                       [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3), (0, 1, 4), (0, 5, 1), (0, 4, 5), (1, 5, 4)]),
              paths["nonmanifold"], "LPS")
    return paths


def test_bad_input(bin_dir, work):
    lca_root, _, _ = truth_points(work)
    out = os.path.join(work, "bad")
    text = os.path.join(work, "text.vtp")
    with open(text, "w") as f:
        f.write("hello, I am not a mesh\n")

    def outputs():
        return ["--centerline", os.path.join(out, "centerline.vtp"), "--arteryTerritories", os.path.join(out, "arteries.vtp"),
                "--segmentTable", os.path.join(out, "segments.tsv"), "--returnparameterfile", os.path.join(out, "return.txt")]

    lca, lv = os.path.join(work, "lca.vtp"), os.path.join(work, "lv.vtp")
    defects = defective_models(work, lca)
    cases = [
        # the mesh defects of issue 8, as Slicer would pass them (LPS .vtp)
        ("empty model", "empty file", ["--artery1", defects["empty"], "--root1", ras(lca_root)] + outputs()),
        ("open surface", "not watertight", ["--artery1", defects["open"], "--root1", "0,0,0"] + outputs()),
        ("NaN coordinates", "non-finite", ["--artery1", defects["nan"], "--root1", ras(lca_root)] + outputs()),
        ("two components", "not one piece", ["--artery1", defects["two"], "--root1", ras(lca_root)] + outputs()),
        ("self-intersecting", "self-intersecting:", ["--artery1", defects["selfx"], "--root1", ras(lca_root)] + outputs()),
        ("non-manifold", "not 2-manifold", ["--artery1", defects["nonmanifold"], "--root1", "0,0,0"] + outputs()),
        ("negative deltaMin", "--deltaMin must be", ["--artery1", lca, "--root1", ras(lca_root), "--deltaMin", "-1"] + outputs()),
        ("missing model", "no such file", ["--artery1", os.path.join(work, "nope.vtp"), "--root1", ras(lca_root)] + outputs()),
        ("missing LV", "no such file", ["--artery1", lca, "--root1", ras(lca_root), "--lv", os.path.join(work, "nope.vtp"),
                                        "--lvTerritories", os.path.join(out, "lv.vtp")] + outputs()),
        ("not a mesh", "not a VTK XML PolyData file", ["--artery1", text, "--root1", ras(lca_root)] + outputs()),
        ("root far from the artery", "mm from the artery", ["--artery1", lca, "--root1", "500,500,500"] + outputs()),
        # LPS given where Slicer gives RAS: the root misses the artery
        ("root in LPS", "mm from the artery", ["--artery1", lca, "--root1", lps(lca_root)] + outputs()),
        # fails only after the whole pipeline ran, when the outputs are about to be written
        ("obstruction far from the arteries", "mm from every artery",
         ["--artery1", lca, "--root1", ras(lca_root), "--lv", lv, "--obstruction", "0,0,-300",
          "--atRisk", os.path.join(out, "at_risk.vtp")] + outputs()),
        ("output folder missing", "no such folder",
         ["--artery1", lca, "--root1", ras(lca_root)] + outputs() + ["--centerline", os.path.join(out, "missing", "c.vtp")]),
        ("root without artery", "without --artery2", ["--artery1", lca, "--root1", ras(lca_root), "--root2", "1,2,3"] + outputs()),
        ("bad point", "expects R,A,S", ["--artery1", lca, "--root1", "1,2"] + outputs()),
        ("bad percentile", "strictly between", ["--artery1", lca, "--root1", ras(lca_root), "--thetaMaxPercentile", "100"] + outputs()),
        ("obstruction without LV", "needs the left-ventricle", ["--artery1", lca, "--root1", ras(lca_root), "--obstruction", "1,2,3"] + outputs()),
    ]
    for name, pattern, args in cases:
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        p = run([os.path.join(bin_dir, MODULE)] + args)
        lines = [line for line in p.stderr.splitlines() if line.strip()]
        check(0 < p.returncode < 128, "%s: exit status %d" % (name, p.returncode))
        check(len(lines) == 1, "%s: %d stderr lines: %r" % (name, len(lines), p.stderr))
        check(lines and pattern in lines[0], "%s: stderr %r lacks %r" % (name, lines[0] if lines else "", pattern))
        check(os.listdir(out) == [], "%s: left %s" % (name, os.listdir(out)))
        check("<filter-end>" not in p.stdout, "%s: reported <filter-end>" % name)


# The labelmap of test_labelmap, LPS mm: voxel (i, j, k) at ORIGIN + (i, j, k) * SPACING.
DIMS, SPACING, ORIGIN = (104, 64, 84), (0.5, 0.5, 0.6), (-26.0, -16.0, -16.0)
TUBE_X, TUBE_TOP = 16.0, 15.0


def segmentation_labels(border=False):
    """1, 2: tubes along z at x = +16 and -16 (LPS); 3: a cup (the shell of radii 8 and 13 below z = 4);
    4: an aorta along x at z = 18 that both tubes end in. `border`: label 3 also on the image border."""
    import numpy as np
    k, j, i = np.meshgrid(*[np.arange(n) for n in DIMS[::-1]], indexing="ij")
    x, y, z = ORIGIN[0] + i * SPACING[0], ORIGIN[1] + j * SPACING[1], ORIGIN[2] + k * SPACING[2]
    labels = np.zeros(k.shape, np.uint8)  # [k, j, i]: i fastest on disk
    r = np.sqrt(x * x + y * y + z * z)
    labels[(r >= 8) & (r <= 13) & (z <= 4)] = 3
    labels[(np.abs(x) <= 22) & (y * y + (z - 18) ** 2 <= 16)] = 4
    for value, cx in ((1, TUBE_X), (2, -TUBE_X)):
        labels[((x - cx) ** 2 + y * y <= 4) & (z >= -10) & (z <= TUBE_TOP)] = value
    if border:
        labels[(i == 0) & (np.abs(y) < 2) & (np.abs(z) < 2)] = 3
    return labels


def write_segmentation(path, labels, names=()):
    """A NRRD in RAS, as some tools write them: the same LPS geometry with x and y negated."""
    head = ["NRRD0004", "type: uint8", "dimension: 3", "space: right-anterior-superior",
            "sizes: %d %d %d" % DIMS,
            "space directions: (%r,0,0) (0,%r,0) (0,0,%r)" % (-SPACING[0], -SPACING[1], SPACING[2]),
            "kinds: domain domain domain", "endian: little", "encoding: raw",
            "space origin: (%r,%r,%r)" % (-ORIGIN[0], -ORIGIN[1], ORIGIN[2])]
    for n, name in enumerate(names):
        head += ["Segment%d_Name:=%s" % (n, name), "Segment%d_LabelValue:=%d" % (n, n + 1), "Segment%d_Layer:=0" % n]
    with open(path, "wb") as f:
        f.write(("\n".join(head) + "\n\n").encode() + labels.tobytes())


def test_labelmap(bin_dir, work):
    work = os.path.join(work, "labelmap")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    seg, border = os.path.join(work, "case.seg.nrrd"), os.path.join(work, "border.nrrd")
    write_segmentation(seg, segmentation_labels(), ("LCA", "RCA", "Myocardium", "Aorta"))
    write_segmentation(border, segmentation_labels(border=True))
    roots = [ras((TUBE_X, 0, TUBE_TOP - 1)), ras((-TUBE_X, 0, TUBE_TOP - 1))]
    obstruction = ras((TUBE_X, 0, 0))

    # The meshes of the labels, as `medialabc mesh` makes them (LPS .vtp), through the model inputs ...
    meshes = {}
    for name in ("LCA", "RCA", "Myocardium"):
        meshes[name] = os.path.join(work, name + ".vtp")
        p = run([os.path.join(bin_dir, "medialabc"), "mesh", "--labelmap", seg, "--label", name, "--out", meshes[name]])
        if not check(p.returncode == 0, "medialabc mesh --label %s: %s" % (name, p.stderr.strip())):
            return

    def outputs(out):
        os.makedirs(out)
        return ["--obstruction", obstruction,
                "--centerline", os.path.join(out, "centerline.vtp"),
                "--arteryTerritories", os.path.join(out, "arteries.vtp"),
                "--lvTerritories", os.path.join(out, "lv_territories.vtp"),
                "--atRisk", os.path.join(out, "at_risk.vtp"),
                "--segmentTable", os.path.join(out, "segments.tsv"),
                "--returnparameterfile", os.path.join(out, "return.txt")]

    models, labelled = os.path.join(work, "models"), os.path.join(work, "labelled")
    p = run([os.path.join(bin_dir, MODULE), "--artery1", meshes["LCA"], "--root1", roots[0], "--artery2", meshes["RCA"],
             "--root2", roots[1], "--lv", meshes["Myocardium"]] + outputs(models))
    if not check(p.returncode == 0, "models: exit status %d: %s" % (p.returncode, p.stderr.strip())):
        return
    # ... and the labelmap volume with its labels (a segment name, a value, a segment name).
    p = run([os.path.join(bin_dir, MODULE), "--labelmap", seg, "--artery1Label", "LCA", "--root1", roots[0],
             "--artery2Label", "2", "--root2", roots[1], "--lvLabel", "Myocardium"] + outputs(labelled))
    if not check(p.returncode == 0, "labelmap: exit status %d: %s" % (p.returncode, p.stderr.strip())):
        return
    check("<filter-end>" in p.stdout, "labelmap: no <filter-end>")

    def returned(out):
        values = {}
        for line in open(os.path.join(out, "return.txt")):
            key, value = [v.strip() for v in line.split("=")]
            values[key] = value
        return values

    a, b = returned(models), returned(labelled)
    check(sorted(a) == sorted(b), "return parameters %s vs %s" % (sorted(a), sorted(b)))
    for key in a:
        if a[key] in ("true", "false"):
            check(a[key] == b.get(key), "%s: models %s, labelmap %s" % (key, a[key], b.get(key)))
        else:
            check(close(float(a[key]), float(b.get(key, "nan")), 1e-9), "%s: models %s, labelmap %s" % (key, a[key], b.get(key)))
    lv_ml = float(b["lvVolumeMl"])
    cup_ml = (segmentation_labels() == 3).sum() * SPACING[0] * SPACING[1] * SPACING[2] / 1000
    check(abs(lv_ml - cup_ml) < 0.03 * cup_ml, "LV %.3f mL, its voxels %.3f mL" % (lv_ml, cup_ml))
    check(float(b["atRiskVolumeMl"]) > 0, "nothing at risk below the obstruction on artery 1")
    check(read_tsv(os.path.join(models, "segments.tsv")) == read_tsv(os.path.join(labelled, "segments.tsv")),
          "segments.tsv differs between the model and the labelmap inputs")
    for name in ("centerline.vtp", "lv_territories.vtp", "at_risk.vtp"):
        m, l = read_vtp(os.path.join(models, name)), read_vtp(os.path.join(labelled, name))
        same = m.GetNumberOfPoints() == l.GetNumberOfPoints() and m.GetNumberOfCells() == l.GetNumberOfCells()
        if check(same, "%s: %d/%d points and cells with models, %d/%d with the labelmap" % (
                name, m.GetNumberOfPoints(), m.GetNumberOfCells(), l.GetNumberOfPoints(), l.GetNumberOfCells())):
            check(all(m.GetPoint(q) == l.GetPoint(q) for q in range(m.GetNumberOfPoints())), "%s: points differ" % name)
    # In LPS, whatever the file's frame: artery 1's axis runs along x = +16, y = 0 (a flip of x or y fails).
    centerline = read_vtp(os.path.join(labelled, "centerline.vtp"))
    artery = centerline.GetCellData().GetArray("ArteryId")
    xs, ys = [], []
    for c in range(centerline.GetNumberOfCells()):
        if artery.GetValue(c) == 0:
            ids = centerline.GetCell(c).GetPointIds()
            for q in range(ids.GetNumberOfIds()):
                x, y, _ = centerline.GetPoint(ids.GetId(q))
                xs.append(x)
                ys.append(y)
    check(xs and abs(sum(xs) / len(xs) - TUBE_X) < 0.3 and abs(sum(ys) / len(ys)) < 0.3,
          "artery 1's centerline is not at LPS x = %g, y = 0 (mean %s, %s)" % (
              TUBE_X, sum(xs) / len(xs) if xs else None, sum(ys) / len(ys) if ys else None))

    # With the aorta's label the artery labels need no root: each is rooted at its ostium, which is
    # reported in RAS; the results are those of a run given these points as roots.
    automatic, given = os.path.join(work, "automatic"), os.path.join(work, "given")
    labels = ["--labelmap", seg, "--artery1Label", "LCA", "--artery2Label", "RCA", "--lvLabel", "Myocardium"]
    p = run([os.path.join(bin_dir, MODULE)] + labels + ["--aortaLabel", "Aorta"] + outputs(automatic))
    if not check(p.returncode == 0, "aorta: exit status %d: %s" % (p.returncode, p.stderr.strip())):
        return
    reported = re.findall(r"automatic root of artery (\d) \(label (\w+), at the aorta\): (\S+),(\S+),(\S+) RAS", p.stdout)
    check([(n, label) for n, label, *_ in reported] == [("1", "LCA"), ("2", "RCA")], "reported roots: %r" % reported)
    if len(reported) == 2:
        for (_, _, r, a_, s_), x in zip(reported, (TUBE_X, -TUBE_X)):
            lps_root = (-float(r), -float(a_), float(s_))  # where the tube enters the aorta's wall, on its axis
            check(abs(lps_root[0] - x) < 0.5 and abs(lps_root[1]) < 0.5 and 13 <= lps_root[2] <= TUBE_TOP + 0.5,
                  "automatic root %r is not at the ostium of the tube at x = %g" % (lps_root, x))
        p = run([os.path.join(bin_dir, MODULE)] + labels + ["--root1", ",".join(reported[0][2:]),
                                                              "--root2", ",".join(reported[1][2:])] + outputs(given))
        check(p.returncode == 0, "given roots: exit status %d: %s" % (p.returncode, p.stderr.strip()))
        check(read_tsv(os.path.join(automatic, "segments.tsv")) == read_tsv(os.path.join(given, "segments.tsv")),
              "segments.tsv differs between the automatic roots and the same points given")

    # Bad input: one stderr line, a non-zero exit, no output file.
    out = os.path.join(work, "bad")
    text = os.path.join(work, "notes.nrrd")
    with open(text, "w") as f:
        f.write("my notes, not an image\n")

    def few_outputs():
        return ["--centerline", os.path.join(out, "centerline.vtp"), "--segmentTable", os.path.join(out, "segments.tsv"),
                "--returnparameterfile", os.path.join(out, "return.txt")]

    L = ["--labelmap", seg]
    cases = [
        ("model and label for artery 1", "not both", L + ["--artery1", meshes["LCA"], "--artery1Label", "1", "--root1", roots[0]]),
        ("model and label for the LV", "not both",
         L + ["--artery1Label", "1", "--root1", roots[0], "--lv", meshes["Myocardium"], "--lvLabel", "3"]),
        ("label without labelmap", "--labelmap is missing", ["--artery1Label", "1", "--root1", roots[0]]),
        ("labelmap without labels", "says which label is which", L + ["--artery1", meshes["LCA"], "--root1", roots[0]]),
        ("no root", "no --root1 point", L + ["--artery1Label", "LCA"]),
        ("absent label", "no voxel has this label", L + ["--artery1Label", "9", "--root1", roots[0]]),
        ("unknown segment", "no segment named 'heart'", L + ["--artery1Label", "heart", "--root1", roots[0]]),
        ("absent LV label", "left-ventricle label '7'", L + ["--artery1Label", "1", "--root1", roots[0], "--lvLabel", "7"]),
        ("label on the border", "touches the image border",
         ["--labelmap", border, "--artery1Label", "1", "--root1", roots[0], "--lvLabel", "3"]),
        ("missing labelmap", "no such file",
         ["--labelmap", os.path.join(work, "nope.nrrd"), "--artery1Label", "1", "--root1", roots[0]]),
        ("not an image", "not a NRRD file", ["--labelmap", text, "--artery1Label", "1", "--root1", roots[0]]),
        ("root in LPS", "mm from the artery", L + ["--artery1Label", "1", "--root1", lps((TUBE_X, 0, TUBE_TOP - 1))]),
        ("aorta label without labelmap", "--labelmap is missing",
         ["--artery1", meshes["LCA"], "--root1", roots[0], "--aortaLabel", "4"]),
        ("absent aorta label", "aorta label '9'", L + ["--artery1Label", "1", "--aortaLabel", "9"]),
        ("artery away from the aorta", "label Myocardium:", L + ["--artery1Label", "Myocardium", "--aortaLabel", "Aorta"]),
    ]
    for name, pattern, args in cases:
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        p = run([os.path.join(bin_dir, MODULE)] + args + few_outputs())
        lines = [line for line in p.stderr.splitlines() if line.strip()]
        check(0 < p.returncode < 128, "%s: exit status %d" % (name, p.returncode))
        check(len(lines) == 1, "%s: %d stderr lines: %r" % (name, len(lines), p.stderr))
        check(lines and pattern in lines[0], "%s: stderr %r lacks %r" % (name, lines[0] if lines else "", pattern))
        check(os.listdir(out) == [], "%s: left %s" % (name, os.listdir(out)))


def main():
    modes = {"xml": test_xml, "prepare": test_prepare, "phantom": test_phantom, "bad_input": test_bad_input,
             "labelmap": test_labelmap}
    if len(sys.argv) != 4 or sys.argv[1] not in modes:
        raise SystemExit(__doc__)
    mode, bin_dir, work = sys.argv[1:]
    modes[mode](bin_dir, work)
    for f in failures:
        print("FAIL:", f)
    print("%s: %s" % (mode, "%d failure(s)" % len(failures) if failures else "ok"))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
