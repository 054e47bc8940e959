#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# `medialabc report`: the AHA table, bullseye.png and report.pdf of a phantom result, without an X
# display (the 3D view is left out, said on stderr and on the page) and under xvfb-run (it is drawn);
# landmarks; bad input, one line each. usage: cli_report_tests.sh BIN_DIR PHANTOM_DIR WORK_DIR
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
  timeout 120 env -u DISPLAY "$bin" "$@" >"$work/stdout" 2>"$work/stderr"; local rc=$?
  local lines; lines=$(grep -c . "$work/stderr")
  if [ $rc -eq 0 ] || [ $rc -ge 124 ]; then bad "$name: exit status $rc"; return; fi
  if ! head -1 "$work/stderr" | grep -q -- "$pattern"; then bad "$name: stderr '$(head -1 "$work/stderr")' lacks '$pattern'"; return; fi
  if [ "$lines" -ne 1 ] && ! grep -q "^usage:" "$work/stderr"; then bad "$name: $lines stderr lines"; return; fi
  if [ -e "$work/out" ] || ls "$work" | grep -q partial; then bad "$name: left a result folder"; return; fi
  ok
}

truth=$phantom/truth.json
point() { /usr/bin/python3 -c "import json; print(','.join(map(repr, $1)))"; }
root=$(point "json.load(open('$truth'))['arteries'][0]['root_click']")
rroot=$(point "json.load(open('$truth'))['arteries'][1]['root_click']")
lad=$(point "[b for b in json.load(open('$truth'))['arteries'][0]['branches'] if b['name']=='LAD'][0]['points'][90]")
if "$bin" run --artery "$phantom/lca.stl" --root "$root" --artery "$phantom/rca.stl" --root "$rroot" --lv "$phantom/lv.stl" \
     --out "$work/heart" --quiet 2>"$work/stderr" &&
   "$bin" run --artery "$phantom/lca.stl" --root "$root" --out "$work/nolv" --quiet 2>"$work/stderr" &&
   "$bin" query --result "$work/heart" --obstruction "$lad" > "$work/q.json" 2>"$work/stderr"
then ok; else bad "run and query: $(head -1 "$work/stderr")"; exit 1; fi

# AHASegment in the result's LV tets and surface: 1-17, every segment present.
if /usr/bin/python3 - "$work/heart" <<'PY'
import sys, vtk
from vtk.util import numpy_support as ns
d = sys.argv[1]
for name, reader in (("lv_territories.vtu", vtk.vtkXMLUnstructuredGridReader()), ("lv_territories.vtp", vtk.vtkXMLPolyDataReader())):
    reader.SetFileName(f"{d}/{name}"); reader.Update()
    a = ns.vtk_to_numpy(reader.GetOutput().GetCellData().GetArray("AHASegment"))
    assert a.min() >= 1 and a.max() <= 17, (name, a.min(), a.max())
    if name.endswith(".vtu"):
        assert sorted(set(a.tolist())) == list(range(1, 18)), name
PY
then ok; else bad "AHASegment in lv_territories.vtu / .vtp"; fi

# check_report DIR OBSTRUCTED(0|1): the TSV's rows, sums and shares, the schema, a one-page PDF, a PNG.
check_report() {
  /usr/bin/python3 - "$1" "$2" "$work/heart/summary.json" "$work/q.json" <<'PY'
import csv, json, struct, sys
d, obstructed = sys.argv[1], sys.argv[2] == "1"
lv = json.load(open(sys.argv[3]))["lv"]["volume_mm3"] / 1000
rows = list(csv.DictReader(open(f"{d}/aha17.tsv"), delimiter="\t"))
assert [int(r["Segment"]) for r in rows] == list(range(1, 18))
assert rows[0]["Name"] == "basal anterior" and rows[16]["Name"] == "apex"
total = sum(float(r["Volume_mL"]) for r in rows)
assert abs(total - lv) < 1e-6 * lv, (total, lv)
for r in rows:
    share = float(r["Volume_mL"]) / lv
    assert 0.01 <= share <= 0.13, (r["Segment"], share)
    arteries = [float(v) for k, v in r.items() if k.startswith("Artery_")]
    branches = [float(v) for k, v in r.items() if k.startswith("Branch_")]
    assert abs(sum(arteries) - 1) < 1e-9 and abs(sum(branches) - 1) < 1e-9, r
    assert abs(float(r["SupplyingFraction"]) - max(branches)) < 1e-9
schema = list(csv.DictReader(open(f"{d}/aha17.schema.tsv"), delimiter="\t"))
assert [s["columnName"] for s in schema] == list(rows[0].keys())
assert any("(LAD)" in s["description"] for s in schema)
if obstructed:
    union = json.load(open(sys.argv[4]))["union"]["at_risk_volume_mm3"] / 1000
    risk = sum(float(r["AtRisk_mL"]) for r in rows)
    assert abs(risk - union) < 1e-6 * max(union, 1), (risk, union)
    assert float(rows[16]["AtRiskFraction"]) > 0.5   # the LAD supplies the apex
else:
    assert "AtRisk_mL" not in rows[0]
png = open(f"{d}/bullseye.png", "rb").read(24)
assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (1560, 1150)
PY
}
# blank_view PPM: the share of non-white pixels where the 3D view is drawn (top left of the page)
view_ink() {
  /usr/bin/python3 - "$1" <<'PY'
import sys, numpy as np
data = open(sys.argv[1], "rb").read()
parts = data.split(maxsplit=4)
w, h = int(parts[1]), int(parts[2])
img = np.frombuffer(parts[4][: w * h * 3], dtype=np.uint8).reshape(h, w, 3)
box = img[int(0.07 * h):int(0.35 * h), int(0.06 * w):int(0.48 * w)]
print(f"{np.mean(box.min(axis=2) < 200):.3f}")
PY
}

# Without a display: the report is written, the 3D view left out and said so, once, on stderr and the page.
if env -u DISPLAY "$bin" report --result "$work/heart" --out "$work/plain" >"$work/stdout" 2>"$work/stderr" &&
   [ "$(grep -c . "$work/stderr")" -eq 1 ] && grep -q "3D view is left out of report.pdf: no X display" "$work/stderr" &&
   check_report "$work/plain" 0 &&
   [ -f "$work/plain/.medialabc-output.json" ] &&
   [ "$(pdfinfo "$work/plain/report.pdf" | awk '/^Pages:/ {print $2}')" = 1 ] &&
   pdftotext "$work/plain/report.pdf" - | tr '\n' ' ' | grep -q "3D view not rendered: no X display" &&
   pdftotext "$work/plain/report.pdf" - | tr '\n' ' ' | grep -q "no obstruction given" &&
   pdftotext "$work/plain/report.pdf" - | grep -q "medialabc 0\." &&
   pdftoppm -r 40 "$work/plain/report.pdf" "$work/plain-page" &&
   [ "$(view_ink "$work/plain-page-1.ppm" | awk '{print ($1 < 0.05)}')" = 1 ]
then ok; else bad "report without a display: $(head -2 "$work/stderr")"; fi

# The page's paths read back as written: a result folder named with "fi" and "fl" (ligatures would turn
# them into one glyph each, U+FB01 and U+FB02, and a copied path would name no folder).
mkdir -p "$work/fifl-profile" && cp -r "$work/heart" "$work/fifl-profile/flat-fish"
if env -u DISPLAY "$bin" report --result "$work/fifl-profile/flat-fish" --out "$work/fifl" >/dev/null 2>"$work/stderr" &&
   pdftotext -layout "$work/fifl/report.pdf" - | grep -qF "Result folder: $work/fifl-profile/flat-fish"
then ok; else bad "the result folder's path is not on the page as written: $(pdftotext -layout "$work/fifl/report.pdf" - 2>/dev/null | grep 'Result folder')"; fi

# Under xvfb-run: the 3D view is drawn; with an obstruction the at-risk columns match `query`.
if xvfb-run -a "$bin" report --result "$work/heart" --obstruction "$lad" --out "$work/risk" >"$work/stdout" 2>"$work/stderr" &&
   [ ! -s "$work/stderr" ] &&
   check_report "$work/risk" 1 &&
   ! pdftotext "$work/risk/report.pdf" - | grep -q "not rendered" &&
   pdftotext "$work/risk/report.pdf" - | grep -q "obstruction 1" &&
   pdftoppm -r 40 "$work/risk/report.pdf" "$work/risk-page" &&
   [ "$(view_ink "$work/risk-page-1.ppm" | awk '{print ($1 > 0.15)}')" = 1 ]
then ok; else bad "report under xvfb-run: $(head -2 "$work/stderr")"; fi

# The same folder again: replaced (a MedialABC output); the true landmarks give nearly the same segments.
if env -u DISPLAY "$bin" report --result "$work/heart" --out "$work/plain" --apex 0,0,-50 --base 0,0,12 \
     --rv-insertion "$lad" 2>/dev/null &&
   /usr/bin/python3 - "$work/plain/aha17.tsv" "$work/risk/aha17.tsv" <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(p), delimiter="\t")) for p in sys.argv[1:3])
for x, y in zip(a, b):
    assert abs(float(x["Volume_mL"]) - float(y["Volume_mL"])) < 0.15 * float(y["Volume_mL"]), (x["Segment"], x["Volume_mL"], y["Volume_mL"])
PY
then ok; else bad "report with landmarks into its own folder"; fi

# run --apex/--base/--rv-insertion: the stored AHASegment is the one report computes from the same
# landmarks, summary.json keeps them, and a report of that result without landmarks uses them.
if "$bin" run --artery "$phantom/lca.stl" --root "$root" --artery "$phantom/rca.stl" --root "$rroot" --lv "$phantom/lv.stl" \
     --apex 0,0,-50 --base 0,0,12 --rv-insertion "$lad" --out "$work/marked" --quiet 2>"$work/stderr" &&
   env -u DISPLAY "$bin" report --result "$work/marked" --out "$work/marked-report" 2>/dev/null &&
   /usr/bin/python3 - "$work/marked" "$work/marked-report/aha17.tsv" "$work/plain/aha17.tsv" <<'PY'
import csv, json, sys
d = sys.argv[1]
marks = json.load(open(f"{d}/summary.json"))["lv"]["aha_landmarks_lps"]
assert marks["apex"] == [0, 0, -50] and marks["base"] == [0, 0, 12] and len(marks["rv_insertion"]) == 3, marks
a, b = (list(csv.DictReader(open(p), delimiter="\t")) for p in sys.argv[2:4])
for x, y in zip(a, b):  # the run's landmarks give the report's segments with the same landmarks
    assert x["Volume_mL"] == y["Volume_mL"], (x["Segment"], x["Volume_mL"], y["Volume_mL"])
PY
then ok; else bad "run with landmarks: $(head -1 "$work/stderr")"; fi
expect_error runsame      "are the same point"     -- run --artery "$phantom/lca.stl" --root "$root" --lv "$phantom/lv.stl" --apex 0,0,-50 --base 0,0,-50 --out "$work/out" --quiet
expect_error runnolv      "need --lv"              -- run --artery "$phantom/lca.stl" --root "$root" --apex 0,0,-50 --out "$work/out" --quiet

mkdir -p "$work/mine"; echo keep > "$work/mine/notes.txt"
expect_error notmine      "--force"                -- report --result "$work/heart" --out "$work/mine"
expect_error nolv         "has no LV"              -- report --result "$work/nolv" --out "$work/out"
expect_error noresult     "no such result"         -- report --result "$work/nothing" --out "$work/out"
expect_error noout        "needs --out"            -- report --result "$work/heart"
expect_error same         "are the same point"     -- report --result "$work/heart" --apex 0,0,-50 --base 0,0,-50 --out "$work/out"
expect_error outside      "lies .* mm outside the LV" -- report --result "$work/heart" --apex 0,0,-150 --out "$work/out"
expect_error onaxis       "lies on the long axis"  -- report --result "$work/heart" --rv-insertion 0,0,-10 --out "$work/out"
expect_error far          "mm from every artery"   -- report --result "$work/heart" --obstruction 0,0,-20 --out "$work/out"
expect_error badpoint     "expects X,Y,Z"          -- report --result "$work/heart" --apex 1,2 --out "$work/out"
[ "$(cat "$work/mine/notes.txt")" = keep ] && ok || bad "a folder not MedialABC's was touched"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
