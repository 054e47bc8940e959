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
          "recenter", "segment-axis", "segment-artery"]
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
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{w}/q/at_risk.vtu"); r.Update(); g = r.GetOutput()
risk = g.GetCellData().GetArray("AtRisk")
assert risk and risk.GetRange() == (0.0, 1.0)
PY
then ok; else bad "run --lv and query"; fi

expect_error far-obstruction "mm from every artery" -- query --result "$work/heart" --obstruction 500,500,500 --out "$work/out"
expect_error no-lv-result    "no --lv"              -- query --result "$work/out-none" --obstruction "$lad"
expect_error no-result       "no such result"       -- query --result "$work/nothing" --obstruction "$lad"
expect_error no-obstruction  "at least one"         -- query --result "$work/heart"
expect_error bad-assignment  "nearest or paper"     -- run --artery "$lca" --root "$root" --assignment best --out "$work/out"
expect_error bad-territory   "no such segment"      -- run --artery "$lca" --root "$root" --lv "$lv" --no-territory 999 --out "$work/out"
expect_error territory-no-lv "needs --lv"           -- run --artery "$lca" --root "$root" --no-territory 0 --out "$work/out"

# a failed run over an existing result leaves the old result untouched
rm -rf "$work/out"; cp -r "$work/out-none" "$work/out"
"$bin" run --artery "$lca" --root 500,500,500 --out "$work/out" 2>/dev/null
if [ -f "$work/out/summary.json" ] && ! ls "$work" | grep -q partial; then ok; else bad "failed run damaged the previous result"; fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
