#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# A careless or hostile user (issue 12): output folders that must never cost a file, extreme numbers,
# hostile XML and misleading messages, through the real executables.
# usage: cli_hostile_tests.sh BIN_DIR PHANTOM_DIR WORK_DIR
set -u
bindir=$(cd "$1" && pwd); phantom=$(cd "$2" && pwd); work=$3
bin=$bindir/medialabc; slicercli=$bindir/MedialABCTerritories
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1; work=$PWD
pass=0; fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_error NAME PATTERN -- ARGS: exit 1 or 2 (not a signal, not a timeout), the first stderr line
# matching PATTERN, one line (or a usage block after it), no *.partial-* left in the work folder.
expect_error() {
  local name=$1 pattern=$2; shift 3
  timeout 60 "$@" >stdout 2>stderr; local rc=$?
  if [ $rc -eq 0 ] || [ $rc -ge 124 ]; then bad "$name: exit status $rc ($(head -1 stderr))"; return 1; fi
  if ! head -1 stderr | grep -q -- "$pattern"; then bad "$name: stderr '$(head -1 stderr)' lacks '$pattern'"; return 1; fi
  if [ "$(grep -c . stderr)" -ne 1 ] && ! grep -q "^usage:" stderr; then bad "$name: $(grep -c . stderr) stderr lines"; return 1; fi
  if find . -name '*.partial-*' | grep -q .; then bad "$name: left a partial folder"; return 1; fi
  ok
}
# expect_ok NAME -- ARGS: exit 0
expect_ok() {
  local name=$1; shift 2
  timeout 300 "$@" >stdout 2>stderr; local rc=$?
  if [ $rc -ne 0 ]; then bad "$name: exit status $rc ($(head -1 stderr))"; return 1; fi
  ok
}
check() { if eval "$2"; then ok; else bad "$1"; fi; }

truth=$phantom/truth.json
click() { /usr/bin/python3 -c "import json; print(','.join(map(repr, json.load(open('$truth'))['arteries'][$1]['root_click'])))"; }
lroot=$(click 0); rroot=$(click 1)
lad=$(/usr/bin/python3 -c "import json; b=[b for b in json.load(open('$truth'))['arteries'][0]['branches'] if b['name']=='LAD'][0]; print(','.join(map(repr, b['points'][len(b['points'])//3])))")
mkdir in; cp "$phantom"/lca.stl "$phantom"/rca.stl "$phantom"/lv.stl in/
A=(--artery in/lca.stl --root "$lroot")

# --- Data loss -------------------------------------------------------------------------------------
# an input's own folder, and any folder holding an input, is never an output (with --force neither)
sum_in=$(cat in/* | md5sum)
expect_error out-is-input-folder "holds the input" -- "$bin" run "${A[@]}" --lv in/lv.stl --out in
expect_error out-is-input-folder-force "holds the input" -- "$bin" run "${A[@]}" --out in --force
expect_error out-is-cwd "holds the input" -- "$bin" run "${A[@]}" --out .
expect_error scene-is-input-folder "holds the input" -- "$bin" run "${A[@]}" --scene in
check "the inputs survive" '[ "$(cat in/* | md5sum)" = "$sum_in" ] && [ "$(ls in | wc -l)" -eq 3 ]'
# a file or a device is never an output folder
echo "my notes" > notes.txt
expect_error out-is-file "not a folder" -- "$bin" run "${A[@]}" --out notes.txt --force
check "the file survives" '[ "$(cat notes.txt)" = "my notes" ]'
if [ "$(id -u)" -eq 0 ]; then
  expect_error out-is-dev-null "not a folder" -- "$bin" run "${A[@]}" --out /dev/null --force
  check "/dev/null is still a character device" '[ -c /dev/null ]'
fi
# --out and --scene the same or nested
expect_error out-eq-scene "apart" -- "$bin" run "${A[@]}" --lv in/lv.stl --out X --scene X
expect_error scene-in-out "apart" -- "$bin" run "${A[@]}" --lv in/lv.stl --out X --scene X/scene
expect_error out-in-scene "apart" -- "$bin" run "${A[@]}" --lv in/lv.stl --out X/out --scene X
check "nothing written for a refused pair" '[ ! -e X ]'
# a stranger's folder is refused; with --force only MedialABC's files go in, the others stay
mkdir theirs; echo "keep me" > theirs/notes.txt; echo "theirs" > theirs/summary.txt
expect_error foreign "not a MedialABC output folder" -- "$bin" run "${A[@]}" --out theirs
check "refusal touched nothing" '[ "$(ls theirs | wc -l)" -eq 2 ]'
expect_ok foreign-force -- "$bin" run "${A[@]}" --out theirs --force
check "--force kept the stranger's files" '[ "$(cat theirs/notes.txt)" = "keep me" ] && [ "$(cat theirs/summary.txt)" = "theirs" ] && [ -f theirs/summary.json ] && [ -f theirs/.medialabc-output.json ]'
expect_ok foreign-again -- "$bin" run "${A[@]}" --lv in/lv.stl --out theirs
check "a second run replaced MedialABC's files only" '[ "$(cat theirs/notes.txt)" = "keep me" ] && [ -f theirs/lv_territories.vtu ]'
expect_ok foreign-no-lv -- "$bin" run "${A[@]}" --out theirs
check "MedialABC's stale files went, the stranger's stayed" '[ ! -e theirs/lv_territories.vtu ] && [ -f theirs/notes.txt ]'
# an empty folder is taken; a MedialABC result is replaced whole
mkdir empty
expect_ok empty-folder -- "$bin" run "${A[@]}" --out empty
check "the empty folder holds the result" '[ -f empty/summary.json ]'
expect_ok rerun -- "$bin" run "${A[@]}" --lv in/lv.stl --out empty
check "the rerun's result is complete" '[ -f empty/lv_territories.vtu ] && ! ls | grep -q "empty\.\(old\|partial\)"'
# a scene read is never written over, nor its Data folder
expect_ok scene -- "$bin" run "${A[@]}" --lv in/lv.stl --scene sc
echo "mine" > sc/mine.txt
sum_sc=$(find sc -type f | sort | xargs cat | md5sum)
expect_error from-scene-onto-itself "apart" -- "$bin" run --from-scene sc --scene sc --force
expect_error from-scene-into-data "apart" -- "$bin" run --from-scene sc --out sc/Data --force
expect_error from-scene-file-into-data "apart" -- "$bin" run --from-scene sc/Scene.mrml --out sc/Data
check "the scene read survives" '[ "$(find sc -type f | sort | xargs cat | md5sum)" = "$sum_sc" ]'
expect_ok scene-again -- "$bin" run "${A[@]}" --lv in/lv.stl --scene sc
check "rewriting a scene keeps a user's file in it" '[ "$(cat sc/mine.txt)" = "mine" ] && [ -f sc/Scene.mrml ]'
# query: its result folder is no output; a stranger's folder needs --force
expect_ok heart -- "$bin" run "${A[@]}" --artery in/rca.stl --root "$rroot" --lv in/lv.stl --out heart
expect_error query-into-result "holds the input" -- "$bin" query --result heart --obstruction "$lad" --out heart
mkdir theirs-q; echo x > theirs-q/x
expect_error query-foreign "not a MedialABC output folder" -- "$bin" query --result heart --obstruction "$lad" --out theirs-q
expect_ok query-foreign-force -- "$bin" query --result heart --obstruction "$lad" --out theirs-q --force
check "query --force kept the stranger's file" '[ -f theirs-q/x ] && [ -f theirs-q/at_risk.vtu ]'
# leftovers of killed runs: a dead process's are cleaned up, an .old- whose folder is gone comes back
# first, a live process's and a stranger's look-alikes stay
mkdir -p left.partial-999999999 left.old-999999999 left.partial-$$ left.partial-abc left.partial-999999998
echo '{"generator": "medialabc run (partial)", "files": []}' > left.partial-999999999/.medialabc-output.json
echo '{"generator": "medialabc run", "files": ["summary.json"]}' > left.old-999999999/.medialabc-output.json
echo '{}' > left.old-999999999/summary.json
echo '{"generator": "medialabc run (partial)", "files": []}' > left.partial-$$/.medialabc-output.json
echo "a user's" > left.partial-999999998/data.txt
expect_ok leftovers -- "$bin" run "${A[@]}" --out left
check "dead leftovers cleaned up, live and foreign kept" '[ ! -e left.partial-999999999 ] && [ ! -e left.old-999999999 ] && [ -d left.partial-$$ ] && [ -d left.partial-abc ] && [ -f left.partial-999999998/data.txt ] && [ -f left/centerline.vtp ]'
rm -rf left.partial-$$ left.partial-abc left.partial-999999998

# scene paths as Slicer reads them: relative with ../, absolute, through a symlink; writing stays inside
expect_ok paths-scene -- "$bin" run "${A[@]}" --lv in/lv.stl --scene sp --out sp-fresh
mkdir -p outside/linked
mv sp/Data/lca.vtp outside/ && mv sp/Data/lv.vtp outside/ && mv sp/Data/lca_roots.mrk.json outside/linked/
ln -s ../../outside/linked sp/Data/link
sed -i "s|fileName=\"Data/lca.vtp\"|fileName=\"../outside/lca.vtp\"|; s|fileName=\"Data/lv.vtp\"|fileName=\"$work/outside/lv.vtp\"|; s|fileName=\"Data/lca_roots.mrk.json\"|fileName=\"Data/link/lca_roots.mrk.json\"|" sp/Scene.mrml
sum_outside=$(find outside -type f | sort | xargs cat | md5sum)
expect_ok paths-from-scene -- "$bin" run --from-scene sp --out sp-again --scene sp-new
check "a scene naming files outside itself reads as the fresh run" 'cmp -s sp-fresh/segments.tsv sp-again/segments.tsv'
check "the new scene holds its own copies, nothing outside was written" '[ -f sp-new/Data/lca.vtp ] && [ -f sp-new/Data/lv.vtp ] && [ "$(find outside -type f | sort | xargs cat | md5sum)" = "$sum_outside" ]'

# --- Crashes -------------------------------------------------------------------------------------
for d in 1e6 1e308; do
  expect_ok "delta-min-$d" -- "$bin" run "${A[@]}" --artery in/rca.stl --root "$rroot" --lv in/lv.stl --delta-min $d --out "dm$d"
  check "delta-min $d keeps each artery's trunk only" '[ "$(tail -n +2 dm$d/segments.tsv | wc -l)" -eq 2 ]'
done
expect_ok slicer-cli-delta-min-1e308 -- "$slicercli" --artery1 in/lca.stl --root1 "$(/usr/bin/python3 -c "x,y,z=map(float,'$lroot'.split(',')); print(f'{-x!r},{-y!r},{z!r}')")" \
  --lv in/lv.stl --deltaMin 1e308 --segmentTable slicer.tsv
check "the Slicer CLI module keeps the trunk" '[ "$(tail -n +2 slicer.tsv | wc -l)" -eq 1 ]'
expect_error root-1e308 "within" -- "$bin" run --artery in/lca.stl --root 1e308,1e308,1e308 --out o
expect_error root-1e6 "within" -- "$bin" run --artery in/lca.stl --root 1e6,0,0 --out o
expect_error root-nan "expects X,Y,Z" -- "$bin" run --artery in/lca.stl --root nan,0,0 --out o
expect_error obstruction-1e308 "within" -- "$bin" query --result heart --obstruction 1e308,0,0
expect_error slicer-cli-root-1e308 "within" -- "$slicercli" --artery1 in/lca.stl --root1 1e308,0,0 --segmentTable s.tsv
/usr/bin/python3 - <<'PY'
n = 200000
open("deep.vtp", "w").write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0">' + "<a>" * n + "</a>" * n + "</VTKFile>\n")
import os
os.makedirs("deepscene", exist_ok=True)
open("deepscene/Scene.mrml", "w").write("<MRML>" + "<a>" * n + "</a>" * n + "</MRML>\n")
os.makedirs("bigattr", exist_ok=True)
open("bigattr/Scene.mrml", "w").write('<MRML><X a="' + "y" * (16 << 20) + '"/></MRML>\n')
os.makedirs("hugescene", exist_ok=True)
with open("hugescene/Scene.mrml", "w") as f:
    f.write('<MRML><X a="'); f.seek(150 << 20); f.write('"/></MRML>\n')
PY
expect_error deep-vtp "nested more than" -- "$bin" check deep.vtp
expect_error deep-vtp-run "nested more than" -- "$bin" run --artery deep.vtp --root 0,0,0 --out o
expect_error deep-scene "nested more than" -- "$bin" run --from-scene deepscene --out o
expect_error big-attribute "more than 1 MB" -- "$bin" run --from-scene bigattr --out o
expect_error huge-scene "larger than 64 MB" -- "$bin" run --from-scene hugescene --out o

# --- Silently wrong answers ----------------------------------------------------------------------
cp -r heart heart-nan-lv; cp -r heart heart-nan-radius; cp -r heart heart-loop
/usr/bin/python3 - <<'PY'
import math, vtk
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName("heart-nan-lv/lv_territories.vtu"); r.Update()
g = r.GetOutput(); g.GetPoints().SetPoint(0, math.nan, 0, 0)
w = vtk.vtkXMLUnstructuredGridWriter(); w.SetFileName("heart-nan-lv/lv_territories.vtu"); w.SetInputData(g); w.Write()
r = vtk.vtkXMLPolyDataReader(); r.SetFileName("heart-nan-radius/centerline.vtp"); r.Update()
c = r.GetOutput(); c.GetPointData().GetArray("Radius").SetTuple1(3, math.nan)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName("heart-nan-radius/centerline.vtp"); w.SetInputData(c); w.Write()
# A segment back from the first segment's second point to its first (the root): a loop.
r = vtk.vtkXMLPolyDataReader(); r.SetFileName("heart-loop/centerline.vtp"); r.Update()
c = r.GetOutput(); ids = vtk.vtkIdList(); c.GetLines().GetCellAtId(0, ids)
lines = vtk.vtkCellArray(); lines.DeepCopy(c.GetLines())
lines.InsertNextCell(2); lines.InsertCellPoint(ids.GetId(1)); lines.InsertCellPoint(ids.GetId(0))
c.SetLines(lines)
for k in range(c.GetCellData().GetNumberOfArrays()):
    a = c.GetCellData().GetArray(k); a.InsertNextTuple(a.GetTuple(0))
seg = c.GetCellData().GetArray("SegmentId"); seg.SetTuple1(seg.GetNumberOfTuples() - 1, seg.GetNumberOfTuples() - 1)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName("heart-loop/centerline.vtp"); w.SetInputData(c); w.Write()
PY
expect_error nan-lv-points "must be finite" -- "$bin" query --result heart-nan-lv --obstruction "$lad"
expect_error nan-radius "Radius" -- "$bin" query --result heart-nan-radius --obstruction "$lad"
expect_error centerline-loop "close a loop" -- "$bin" query --result heart-loop --obstruction "$lad"

# --- The phantom and remesh tools' outputs ------------------------------------------------------
phantom_bin=$bindir/medialabc-phantom; remesh_bin=$bindir/medialabc-remesh
mkdir users-folder; echo precious > precious.txt; cp precious.txt users-folder/lca.stl
expect_error phantom-stranger "not a MedialABC output folder" -- "$phantom_bin" --seed 1 --out users-folder
check "phantom kept a stranger's lca.stl" '[ "$(cat users-folder/lca.stl)" = precious ] && [ "$(ls -A users-folder)" = lca.stl ]'
echo x > users-file
expect_error phantom-file "not a folder" -- "$phantom_bin" --out users-file
expect_ok phantom-new -- "$phantom_bin" --seed 1 --out phantom-out
echo mine > phantom-out/notes.txt
expect_ok phantom-again -- "$phantom_bin" --seed 2 --out phantom-out
check "phantom rewrote its own folder, kept the user's file" \
  '[ "$(cat phantom-out/notes.txt)" = mine ] && grep -q "\"seed\": 2" phantom-out/truth.json'
expect_ok phantom-force -- "$phantom_bin" --seed 1 --force --out users-folder
check "phantom --force wrote the phantom" '[ -f users-folder/truth.json ] && ! cmp -s users-folder/lca.stl precious.txt'
expect_error remesh-itself "is the input itself" -- "$remesh_bin" phantom-out/lca.stl phantom-out/lca.stl --density 2
cp users-file kept.stl
expect_error remesh-exists "exists (--force" -- "$remesh_bin" phantom-out/lca.stl kept.stl --density 2
check "remesh kept an existing file" '[ "$(cat kept.stl)" = x ]'
expect_error remesh-no-folder "its folder does not exist" -- "$remesh_bin" phantom-out/lca.stl nowhere/x.stl --density 2
expect_error remesh-nan "expects a number" -- "$remesh_bin" phantom-out/lca.stl new.stl --density nan
expect_ok remesh-force -- "$remesh_bin" phantom-out/lca.stl kept.stl --density 2 --force
check "remesh --force replaced the file, left no partial" '! cmp -s kept.stl users-file && ! ls | grep -q partial'

# --- Misleading messages -------------------------------------------------------------------------
/usr/bin/python3 -c "
import random; random.seed(1)
open('text.stl', 'w').write(''.join(random.choice('abc def\n') for _ in range(200000)))"
mkfifo fifo.stl
mkdir folder.stl
expect_error text-stl "neither an ASCII STL" -- "$bin" check text.stl
expect_error fifo "not a regular file" -- "$bin" check fifo.stl
expect_error dev-zero "not a regular file" -- "$bin" check /dev/zero
expect_error fifo-run "not a regular file" -- "$bin" run --artery fifo.stl --root 0,0,0 --out o
expect_error directory "is a directory" -- "$bin" check folder.stl
expect_error scale-1e308 "must be finite" -- "$bin" check in/lca.stl --scale 1e308
expect_error theta-both "not both" -- "$bin" run "${A[@]}" --theta-max-percentile 50 --theta-max 90 --out o
expect_ok percentile-extreme -- "$bin" run "${A[@]}" --theta-max-percentile 99.99999999999999 --out p
check "theta_max stays an angle" '/usr/bin/python3 -c "import json,sys; t=json.load(open(\"p/summary.json\"))[\"arteries\"][0][\"thresholds\"][\"theta_max_deg\"]; sys.exit(0 if 0 < t <= 180 else 1)"'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
