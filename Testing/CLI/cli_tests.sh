#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# The command-line contract and bad input: usage: cli_tests.sh BIN_DIR PHANTOM_DIR WORK_DIR
# Each case checks the exit status, that stderr is ONE line naming the file and the problem,
# that nothing crashed (status < 128) and that no result folder was left behind.
set -u
bin=$1/medialabc; phantom=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
pass=0; fail=0
ok()   { pass=$((pass + 1)); }
bad()  { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_error NAME PATTERN -- ARGS: non-zero (not a signal), one stderr line matching PATTERN, no $work/out
expect_error() {
  local name=$1 pattern=$2; shift 3
  rm -rf "$work/out"
  timeout 120 "$bin" "$@" >"$work/stdout" 2>"$work/stderr"; local rc=$?
  local lines; lines=$(grep -c . "$work/stderr")
  if [ $rc -eq 0 ] || [ $rc -ge 124 ]; then bad "$name: exit status $rc"; return; fi
  if ! head -1 "$work/stderr" | grep -q -- "$pattern"; then bad "$name: stderr '$(head -1 "$work/stderr")' lacks '$pattern'"; return; fi
  if [ "$lines" -ne 1 ] && ! grep -q "^usage:" "$work/stderr"; then bad "$name: $lines stderr lines"; return; fi
  if [ -e "$work/out" ] || ls "$work" | grep -q partial; then bad "$name: left a result folder"; return; fi
  ok
}

lca=$phantom/lca.stl
root=$(/usr/bin/python3 -c "import json; print(','.join(map(repr, json.load(open('$phantom/truth.json'))['arteries'][0]['root_click'])))")

: > "$work/empty.stl"
mkdir -p "$work/dir.stl"
echo "hello, I am not a mesh" > "$work/text.stl"
head -c 5000 "$lca" > "$work/truncated.stl"
printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n' > "$work/open.stl"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\nnan 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$work/nan.ply"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/tri.off"

expect_error missing     "no such file"        -- check "$work/nope.stl"
expect_error empty       "empty file"          -- check "$work/empty.stl"
expect_error directory   "is a directory"      -- check "$work/dir.stl"
expect_error notamesh    "not a mesh"          -- check "$work/text.stl"
expect_error truncated   "truncated binary STL" -- check "$work/truncated.stl"
expect_error open        "not watertight"      -- check "$work/open.stl"
expect_error open-off    "not watertight"      -- check "$work/tri.off"
expect_error nan         "non-finite"          -- check "$work/nan.ply"
expect_error format      "unsupported mesh format" -- check "$phantom/truth.json"
expect_error farroot     "mm from the artery"  -- run --artery "$lca" --root 500,500,500 --out "$work/out"
expect_error noroot      "no --root"           -- run --artery "$lca" --out "$work/out"
expect_error badpoint    "expects X,Y,Z"       -- run --artery "$lca" --root 1,2 --out "$work/out"
expect_error nout        "needs --out"         -- run --artery "$lca" --root "$root"
expect_error percentile  "strictly between"    -- run --artery "$lca" --root "$root" --theta-max-percentile 100 --out "$work/out"
expect_error badoption   "unknown option"      -- run --artery "$lca" --root "$root" --frobnicate --out "$work/out"
expect_error openrun     "not watertight"      -- run --artery "$work/open.stl" --root 0,0,0 --out "$work/out"

# defective meshes made from the phantom: refused with the count, then repaired or warned about
/usr/bin/python3 - "$phantom" "$work" <<'PY'
import sys, numpy as np, vtk
from vtk.util import numpy_support as ns
src, work = sys.argv[1], sys.argv[2]
def read(path):
    r = vtk.vtkSTLReader(); r.SetFileName(path); r.Update(); return r.GetOutput()
def write(poly, path):
    w = vtk.vtkSTLWriter(); w.SetFileName(path); w.SetInputData(poly); w.SetFileTypeToBinary(); w.Write()
lca = read(f"{src}/lca.stl")
# two components: the LCA and the RCA in one file
app = vtk.vtkAppendPolyData(); app.AddInputData(lca); app.AddInputData(read(f"{src}/rca.stl")); app.Update()
write(app.GetOutput(), f"{work}/two.stl")
# inverted normals
rev = vtk.vtkReverseSense(); rev.SetInputData(lca); rev.Update(); write(rev.GetOutput(), f"{work}/inverted.stl")
# in metres
t = vtk.vtkTransform(); t.Scale(0.001, 0.001, 0.001)
tf = vtk.vtkTransformPolyDataFilter(); tf.SetInputData(lca); tf.SetTransform(t); tf.Update(); write(tf.GetOutput(), f"{work}/metres.stl")
# self-intersecting: one vertex pushed through the opposite wall
pts = ns.vtk_to_numpy(lca.GetPoints().GetData()).copy()
normals = vtk.vtkPolyDataNormals(); normals.SetInputData(lca); normals.ComputePointNormalsOn(); normals.SplittingOff(); normals.Update()
n = ns.vtk_to_numpy(normals.GetOutput().GetPointData().GetNormals())
poly = vtk.vtkPolyData(); poly.DeepCopy(normals.GetOutput())
p = ns.vtk_to_numpy(poly.GetPoints().GetData())
p[100] -= 6.0 * n[100]
poly.GetPoints().Modified(); write(poly, f"{work}/selfx.stl")
# non-manifold: two tetrahedra sharing one edge
open(f"{work}/nonmanifold.off", "w").write("OFF\n6 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0\n0 0 -1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n3 0 5 1\n3 0 4 5\n3 1 5 4\n")
PY
/usr/bin/python3 -c "
import struct
f = open('$work/huge.stl', 'wb'); f.write(b'x' * 80 + struct.pack('<I', 20000000)); f.truncate(84 + 50 * 20000000)"
expect_error too-large    "too large"           -- run --artery "$work/huge.stl" --root 0,0,0 --out "$work/out"
rm -f "$work/huge.stl"
expect_error components   "not one piece: 2 connected components" -- check "$work/two.stl"
expect_error selfx        "self-intersecting:"  -- check "$work/selfx.stl"
expect_error nonmanifold  "not 2-manifold"      -- check "$work/nonmanifold.off"
expect_error holes        "not watertight"      -- run --artery "$phantom/../seed1-holes/lca.stl" --root "$root" --out "$work/out"
# the same bad meshes through run: refused the same way, no result folder
for c in "missing|no such file|$work/nope.stl" "empty|empty file|$work/empty.stl" "directory|is a directory|$work/dir.stl" \
         "notamesh|not a mesh|$work/text.stl" "truncated|truncated binary STL|$work/truncated.stl" \
         "nan|non-finite|$work/nan.ply" "open-off|not watertight|$work/tri.off" \
         "components|not one piece|$work/two.stl" "selfx|self-intersecting:|$work/selfx.stl" \
         "nonmanifold|not 2-manifold|$work/nonmanifold.off"; do
  IFS='|' read -r name pattern file <<<"$c"
  expect_error "run-$name" "$pattern" -- run --artery "$file" --root "$root" --out "$work/out"
  expect_error "run-lv-$name" "$pattern" -- run --artery "$lca" --root "$root" --lv "$file" --out "$work/out"
done
if "$bin" check "$work/two.stl" --repair >/dev/null 2>"$work/stderr" && grep -q "kept the largest of 2 components" "$work/stderr"; then ok; else bad "--repair keeps the largest component: $(cat "$work/stderr")"; fi
if "$bin" check "$work/inverted.stl" >/dev/null 2>"$work/stderr" && grep -q "orientation reversed" "$work/stderr"; then ok; else bad "inverted normals are turned and said: $(cat "$work/stderr")"; fi
if "$bin" check "$work/metres.stl" >/dev/null 2>"$work/stderr" && grep -q "may be in metres" "$work/stderr"; then ok; else bad "metres are noticed: $(cat "$work/stderr")"; fi
if "$bin" check "$work/metres.stl" --scale 1000 >/dev/null 2>"$work/stderr" && ! grep -q "metres" "$work/stderr"; then ok; else bad "--scale 1000 fixes metres"; fi
rm -rf "$work/out"
if "$bin" run --artery "$phantom/../seed1-holes/lca.stl" --root "$root" --repair --out "$work/out" >/dev/null 2>"$work/stderr" &&
   [ "$(grep -c "filled a hole" "$work/stderr")" -eq 3 ] && [ -f "$work/out/summary.json" ]; then ok; else bad "run --repair on the holed phantom: $(cat "$work/stderr")"; fi
rm -rf "$work/out"

# check on a good mesh: exit 0 and JSON with the diagnostics
if "$bin" check "$lca" > "$work/check.json" 2>"$work/stderr" &&
   /usr/bin/python3 -c "import json,sys; d=json.load(open('$work/check.json'))['diagnostics']; sys.exit(0 if d['boundary_edges']==0 and d['genus']==0 and d['components']==1 and d['volume_mm3']>0 else 1)"; then ok; else bad "check on the phantom"; fi

# run: every file of the contract (kept as out-none: a result without an LV), with the documented arrays and columns
if "$bin" run --artery "$lca" --root "$root" --out "$work/out" >/dev/null 2>"$work/stderr" &&
   /usr/bin/python3 - "$work/out" <<'PY'
import json, sys, vtk
d = sys.argv[1]
for f in ["centerline.vtp", "arteries.vtp", "segments.tsv", "segments.schema.tsv", "summary.json"]:
    open(f"{d}/{f}").close()
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(f"{d}/centerline.vtp"); r.Update(); c = r.GetOutput()
assert c.GetPointData().GetArray("Radius") and c.GetPointData().GetArray("NodeId")
for a in ["SegmentId", "ParentSegmentId", "ArteryId"]:
    assert c.GetCellData().GetArray(a), a
assert c.GetFieldData().GetAbstractArray("SPACE").GetValue(0) == "LPS"
rows = open(f"{d}/segments.tsv").read().split("\n")
assert rows[0].split("\t")[:3] == ["SegmentId", "ArteryId", "ParentSegmentId"], rows[0]
assert len([x for x in rows[1:] if x]) == c.GetNumberOfCells()
s = json.load(open(f"{d}/summary.json"))["arteries"][0]
stages = ["check", "cdt", "graph", "forward", "backward", "outrageous", "shave", "straighten", "prune",
          "recenter", "junction", "segment-axis", "segment-artery"]
assert list(s["stages"]) == sorted(stages) or set(s["stages"]) == set(stages), s["stages"].keys()
assert s["thresholds"]["delta_min"] > 0 and 0 < s["thresholds"]["theta_max_deg"] <= 180
PY
then ok; else bad "run output contract"; fi
cp -r "$work/out" "$work/out-none"

# run --lv and query: territory files, columns, the JSON answer and at_risk.vtu
lv=$phantom/lv.stl
rca=$phantom/rca.stl
rroot=$(/usr/bin/python3 -c "import json; print(','.join(map(repr, json.load(open('$phantom/truth.json'))['arteries'][1]['root_click'])))")
lad=$(/usr/bin/python3 -c "import json; b=[b for b in json.load(open('$phantom/truth.json'))['arteries'][0]['branches'] if b['name']=='LAD'][0]; print(','.join(map(repr, b['points'][len(b['points'])//3])))")
if "$bin" run --artery "$lca" --root "$root" --artery "$rca" --root "$rroot" --lv "$lv" --out "$work/heart" >/dev/null 2>"$work/stderr" &&
   "$bin" query --result "$work/heart" --obstruction "$lad" --obstruction "$root" --out "$work/q" > "$work/q.json" 2>"$work/stderr" &&
   /usr/bin/python3 - "$work" <<'PY'
import json, sys, vtk
w = sys.argv[1]
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{w}/heart/lv_territories.vtu"); r.Update(); g = r.GetOutput()
for a in ["SegmentId", "NodeId", "ArteryId"]:
    assert g.GetCellData().GetArray(a), a
p = vtk.vtkXMLPolyDataReader(); p.SetFileName(f"{w}/heart/lv_territories.vtp"); p.Update()
assert p.GetOutput().GetCellData().GetArray("SegmentId")
head = open(f"{w}/heart/segments.tsv").readline().rstrip("\n").split("\t")
assert head[-2:] == ["TerritoryVolume_mm3", "TerritoryFraction"], head
rows = [l.split("\t") for l in open(f"{w}/heart/segments.tsv").read().split("\n")[1:] if l]
assert abs(sum(float(x[-1]) for x in rows) - 1) < 1e-6
q = json.load(open(f"{w}/q.json"))
a, b = q["obstructions"]
assert 0 < a["at_risk_volume_mm3"] < b["at_risk_volume_mm3"], (a, b)   # the root puts more at risk than mid-LAD
assert abs(q["union"]["at_risk_volume_mm3"] - b["at_risk_volume_mm3"]) < 1e-6  # the union is the root's answer
for k in ["node", "segment", "downstream_segments", "at_risk_volume_mm3", "at_risk_fraction"]:
    assert k in a, k
for o in q["obstructions"]:
    bif = o["bifurcation"]
    assert set(bif) >= {"upstream_branch_point", "downstream_branch_point", "lesion"}, bif
    for side in ("upstream_branch_point", "downstream_branch_point"):
        assert bif[side] is None or (bif[side]["distance_mm"] >= 0 and len(bif[side]["position"]) == 3), bif
    if bif["lesion"]:
        assert bif["at_risk_volume_with_side_branch_mm3"] >= bif["at_risk_volume_without_side_branch_mm3"], bif
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{w}/q/at_risk.vtu"); r.Update(); g = r.GetOutput()
risk = g.GetCellData().GetArray("AtRisk")
assert risk and risk.GetRange() == (0.0, 1.0)
PY
then ok; else bad "run --lv and query"; fi

# frames: the LV as a RAS-tagged VTP (as Slicer saves a model in RAS), the arteries as untagged STL (LPS);
# the same territories as the all-LPS run, and query --ras with the RAS point gives the same answer
/usr/bin/python3 - "$lv" "$work/lv-ras.vtp" <<'PY'
import sys, vtk
r = vtk.vtkSTLReader(); r.SetFileName(sys.argv[1]); r.Update(); m = r.GetOutput()
t = vtk.vtkTransform(); t.Scale(-1, -1, 1)
f = vtk.vtkTransformPolyDataFilter(); f.SetTransform(t); f.SetInputData(m); f.Update(); o = f.GetOutput()
s = vtk.vtkStringArray(); s.SetName("SPACE"); s.InsertNextValue("RAS"); o.GetFieldData().AddArray(s)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(o); w.Write()
PY
ladras=$(/usr/bin/python3 -c "x,y,z=map(float,'$lad'.split(',')); print(f'{-x!r},{-y!r},{z!r}')")
if "$bin" run --artery "$lca" --root "$root" --artery "$rca" --root "$rroot" --lv "$work/lv-ras.vtp" --out "$work/heart-ras" >/dev/null 2>"$work/stderr" &&
   "$bin" query --result "$work/heart-ras" --obstruction "$ladras" --ras > "$work/q-ras.json" 2>"$work/stderr" &&
   "$bin" query --result "$work/heart" --obstruction "$lad" > "$work/q-lps.json" 2>"$work/stderr" &&
   /usr/bin/python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
def rows(d):
    return [l.split("\t") for l in open(f"{w}/{d}/segments.tsv").read().split("\n")[1:] if l]
a, b = rows("heart"), rows("heart-ras")
assert len(a) == len(b) and all(abs(float(x[-2]) - float(y[-2])) <= 1e-6 * max(1.0, float(x[-2])) for x, y in zip(a, b)), "territories differ"
frames = json.load(open(f"{w}/heart-ras/summary.json"))["input_frames"]
assert sorted(frames.values()) == ["LPS", "LPS", "RAS"], frames
qa, qb = (json.load(open(f"{w}/{q}"))["union"]["at_risk_volume_mm3"] for q in ["q-lps.json", "q-ras.json"])
assert abs(qa - qb) <= 1e-6 * qa, (qa, qb)
PY
then ok; else bad "RAS-tagged LV and query --ras"; fi

expect_error far-obstruction "mm from every artery" -- query --result "$work/heart" --obstruction 500,500,500 --out "$work/out"
expect_error no-lv-result    "no --lv"              -- query --result "$work/out-none" --obstruction "$lad"
expect_error no-result       "no such result"       -- query --result "$work/nothing" --obstruction "$lad"
expect_error no-obstruction  "at least one"         -- query --result "$work/heart"
expect_error bad-assignment  "nearest or paper"     -- run --artery "$lca" --root "$root" --assignment best --out "$work/out"
expect_error bad-lv-tets     "delaunay or cdt"      -- run --artery "$lca" --root "$root" --lv "$lv" --lv-tets tetgen --out "$work/out"
expect_error bad-territory   "no such segment"      -- run --artery "$lca" --root "$root" --lv "$lv" --no-territory 999 --out "$work/out"
expect_error territory-no-lv "needs --lv"           -- run --artery "$lca" --root "$root" --no-territory 0 --out "$work/out"

# the LV's tets: the Delaunay cells inside by default, TetGen's CDT with --lv-tets cdt; summary.json says which
if "$bin" run --artery "$lca" --root "$root" --lv "$lv" --lv-tets cdt --out "$work/heart-cdt" >/dev/null 2>"$work/stderr" &&
   python3 - "$work/heart/summary.json" "$work/heart-cdt/summary.json" <<'PY'
import json, sys
d, c = (json.load(open(f))["lv"] for f in sys.argv[1:3])
assert d["tets"] == "delaunay" and c["tets"] == "cdt", (d["tets"], c["tets"])
assert d["stages"]["tets-lv"]["ran"] and c["stages"]["tets-lv"]["ran"], (d["stages"], c["stages"])
assert abs(d["volume_mm3"] / c["volume_mm3"] - 1) < 0.005, (d["volume_mm3"], c["volume_mm3"])
PY
then ok; else bad "run --lv-tets: $(cat "$work/stderr")"; fi

# a failed run over an existing result leaves the old result untouched
rm -rf "$work/out"; cp -r "$work/out-none" "$work/out"
"$bin" run --artery "$lca" --root 500,500,500 --out "$work/out" 2>/dev/null
if [ -f "$work/out/summary.json" ] && ! ls "$work" | grep -q partial; then ok; else bad "failed run damaged the previous result"; fi

# run --scene: a Slicer scene folder (Scene.mrml + Data/) with the inputs and results, valid for Slicer
# (validate_scene.py); --from-scene with another delta_min gives the segments of a fresh run with it
mrml=$(dirname "$0")/../MRML
if "$bin" run --artery "$lca" --root "$root" --artery "$rca" --root "$rroot" --lv "$lv" --obstruction "$lad" \
              --scene "$work/scene" --out "$work/scene-out" >/dev/null 2>"$work/stderr" &&
   /usr/bin/python3 "$mrml/validate_scene.py" "$work/scene" >/dev/null &&
   /usr/bin/python3 - "$work" <<'PY'
import sys, xml.etree.ElementTree as ET
w = sys.argv[1]
root = ET.parse(f"{w}/scene/Scene.mrml").getroot()
tags = [e.tag for e in root]
for t in ["Model", "ModelDisplay", "ModelStorage", "MarkupsFiducial", "MarkupsJsonStorage", "Table", "TableStorage",
          "ColorTable", "ColorTableStorage", "ScriptedModule"]:
    assert t in tags, t
assert tags.count("Model") == 8, tags.count("Model")  # 2 arteries, LV, centerline, 2 territories, 2 at risk
# the scene's segment table holds the result folder's rows
ours = [l.split("\t") for l in open(f"{w}/scene/Data/MedialABC_segments.tsv").read().split("\n")[1:] if l]
theirs = [l.split("\t") for l in open(f"{w}/scene-out/segments.tsv").read().split("\n")[1:] if l]
assert len(ours) == len(theirs)
for x, y in zip(ours, theirs):
    assert all(abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b))) for a, b in zip(x, y)), (x, y)
PY
then ok; else bad "run --scene"; fi
if "$bin" run --from-scene "$work/scene" --delta-min 2 --scene "$work/scene2" --out "$work/continued" >/dev/null 2>"$work/stderr" &&
   "$bin" run --artery "$lca" --root "$root" --artery "$rca" --root "$rroot" --lv "$lv" --delta-min 2 --out "$work/fresh" >/dev/null 2>&1 &&
   cmp -s "$work/continued/segments.tsv" "$work/fresh/segments.tsv" &&
   /usr/bin/python3 "$mrml/validate_scene.py" "$work/scene2" >/dev/null &&
   grep -q 'parameter[0-9]*="DeltaMin 2"' "$work/scene2/Scene.mrml" && grep -q 'DeltaMinMode Value' "$work/scene2/Scene.mrml"
then ok; else bad "run --from-scene --delta-min 2 differs from a fresh run"; fi

expect_error no-scene        "no such scene"        -- run --from-scene "$work/nothing" --scene "$work/out"
expect_error scene-and-input "from-scene"           -- run --from-scene "$work/scene" --artery "$lca" --root "$root" --scene "$work/out"
expect_error obstruction-lv  "needs --lv"           -- run --artery "$lca" --root "$root" --obstruction "$lad" --scene "$work/out"
expect_error obstruction-far "mm from every artery" -- run --artery "$lca" --root "$root" --lv "$lv" --obstruction 500,500,500 --scene "$work/out"
expect_error obstruction-no-scene "needs --scene"   -- run --artery "$lca" --root "$root" --obstruction "$lad" --out "$work/out"

# run --sensitivity: 25 settings in sensitivity.tsv (+ schema), the run's own first and equal to query's answer
expect_error sens-no-obstruction "--sensitivity needs --out DIR and an --obstruction" -- \
  run --artery "$lca" --root "$root" --lv "$lv" --sensitivity --out "$work/out"
expect_error sens-no-lv "--sensitivity needs --lv or --lv-label" -- \
  run --artery "$lca" --root "$root" --obstruction "$lad" --sensitivity --out "$work/out"
if "$bin" run --artery "$lca" --root "$root" --artery "$rca" --root "$rroot" --lv "$lv" --obstruction "$lad" --sensitivity \
     --out "$work/sens" >"$work/stdout" 2>"$work/stderr" &&
   grep -q "^medialabc: obstruction 1 at risk: [0-9.]* mL, [0-9.]*-[0-9.]* mL over the sweep (25 settings" "$work/stdout" &&
   /usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
rows = list(csv.DictReader(open(f"{w}/sens/sensitivity.tsv"), delimiter="\t"))
schema = [r["columnName"] for r in csv.DictReader(open(f"{w}/sens/sensitivity.schema.tsv"), delimiter="\t")]
q = json.load(open(f"{w}/q-lps.json"))  # query --result heart --obstruction $lad, above
assert len(rows) == 25 and schema == list(rows[0].keys()), (len(rows), schema)
assert rows[0]["Chosen"] == "1" and sum(r["Chosen"] == "1" for r in rows) == 1
grid = {(float(r["DeltaMinScale"]), float(r["ThetaMaxPercentile"])) for r in rows}
assert grid == {(s, p) for s in (0.5, 0.71, 1, 1.41, 2) for p in (90, 92.5, 95, 97.5, 99)}, grid
own = float(rows[0]["AtRisk_mm3_1"])
expected = q["obstructions"][0]["at_risk_volume_mm3"]
assert abs(own - expected) <= 1e-6 * expected, (own, expected)
half = [r for r in rows if r["DeltaMinScale"] == "0.5"]
assert all(abs(float(r["DeltaMin_mm_0"]) - 0.5 * float(rows[0]["DeltaMin_mm_0"])) < 1e-9 for r in half)
s = json.load(open(f"{w}/sens/summary.json"))["sensitivity"]
assert s["settings"] == 25 and s["at_risk"][0].endswith("mL over the sweep"), s
PY
then ok; else bad "run --sensitivity: $(head -3 "$work/stderr")"; fi
check_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ]; }
if check_png "$work/sens/sensitivity.png" &&
   env -u DISPLAY "$bin" report --result "$work/sens" --obstruction "$lad" --out "$work/sens-report" >/dev/null 2>&1 &&
   pdftotext "$work/sens-report/report.pdf" - | tr '\n' ' ' | grep -q "obstruction 1: [0-9.]* mL, [0-9.]*-[0-9.]* mL over the sweep" &&
   env -u DISPLAY "$bin" report --result "$work/sens" --obstruction "$root" --out "$work/sens-report2" >/dev/null 2>&1 &&
   pdftotext "$work/sens-report2/report.pdf" - | tr '\n' ' ' | grep -q "the run's sweep was for other obstruction points"
then ok; else bad "sensitivity.png and the report's sensitivity line"; fi

# the progress line: on a terminal, stage and elapsed seconds redrawn with \r and ended by a newline;
# nothing extra on stderr when it is not a terminal, nor on a terminal with --quiet
if "$bin" run --artery "$lca" --root "$root" --out "$work/quiet" >/dev/null 2>"$work/stderr" && [ ! -s "$work/stderr" ] &&
   "$bin" run --artery "$lca" --root "$root" --out "$work/quiet" --quiet >/dev/null 2>"$work/stderr" && [ ! -s "$work/stderr" ]
then ok; else bad "run without a terminal printed on stderr: $(cat "$work/stderr")"; fi
if command -v script >/dev/null; then # script(1) gives the run a terminal and relays what it prints there
  tty_run() { script -qec "'$bin' run --artery '$lca' --root '$root' --out '$work/tty' --force $* >/dev/null" /dev/null </dev/null; }
  if tty_run >"$work/tty-stderr" && grep -q $'\r''medialabc: .*: cdt, [0-9.]* s' "$work/tty-stderr" &&
     [ "$(tail -c 1 "$work/tty-stderr" | od -An -c | tr -d ' ')" = '\n' ]
  then ok; else bad "run on a terminal shows no progress line: $(od -c "$work/tty-stderr" | head -3)"; fi
  if tty_run --quiet >"$work/tty-stderr" && [ ! -s "$work/tty-stderr" ]
  then ok; else bad "run --quiet on a terminal printed: $(od -c "$work/tty-stderr" | head -3)"; fi
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
