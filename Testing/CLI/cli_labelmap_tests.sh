#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# `medialabc mesh` (issue 16): a labelmap's label to a mesh file, and every bad input refused with one
# line, a non-zero exit and no output file. The labelmaps are written here by /usr/bin/python3 with
# numpy, headers by hand.
# usage: cli_labelmap_tests.sh BIN_DIR WORK_DIR
set -u
bin=$(cd "$1" && pwd)/medialabc; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
pass=0; fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_error NAME PATTERN -- ARGS: exit 1 or 2, the first stderr line matching PATTERN, one line (or a
# usage block after it), no out.* or partial file written.
expect_error() {
  local name=$1 pattern=$2; shift 3
  rm -f out.vtp out.stl
  timeout 60 "$@" >stdout 2>stderr; local rc=$?
  if [ $rc -eq 0 ] || [ $rc -ge 124 ]; then bad "$name: exit status $rc ($(head -1 stderr))"; return 1; fi
  if ! head -1 stderr | grep -q -- "$pattern"; then bad "$name: stderr '$(head -1 stderr)' lacks '$pattern'"; return 1; fi
  if [ "$(grep -c . stderr)" -ne 1 ] && ! grep -q "^usage:" stderr; then bad "$name: $(grep -c . stderr) stderr lines"; return 1; fi
  if ls -a | grep -q -e '^out\.' -e 'partial'; then bad "$name: wrote $(ls -a | grep -e '^out\.' -e partial)"; return 1; fi
  ok
}
check() { if eval "$2"; then ok; else bad "$1"; fi; }

/usr/bin/python3 - <<'EOF' || { echo "FAIL: could not write the labelmaps"; exit 1; }
import gzip, struct
import numpy as np

dims = (40, 36, 30)                               # i, j, k
k, j, i = np.meshgrid(*[np.arange(n) for n in dims[::-1]], indexing="ij")
shape = ((i - 20) / 12.0) ** 2 + ((j - 18) / 9.0) ** 2 + ((k - 15) / 7.0) ** 2 <= 1
labels = np.where(shape, 1, 0).astype(np.uint8)   # array [k, j, i]: i fastest on disk
labels[14:17, 3:5, 19:22] = 2                     # a small second label
directions = [(0.4, 0, 0), (0, 0.5, 0), (0, 0, 0.7)]

def nrrd(path, data, type_="uint8", dimension=3, sizes=dims, directions=directions, origin=(1, 2, 3),
         encoding="raw", extra="", payload=None):
    head = ["NRRD0004", "type: " + type_, "dimension: %d" % dimension, "space: left-posterior-superior",
            "sizes: " + " ".join(map(str, sizes)),
            "space directions: " + " ".join("(%s)" % ",".join(map(str, d)) for d in directions),
            "kinds: " + " ".join(["domain"] * dimension), "endian: little", "encoding: " + encoding,
            "space origin: (%s)" % ",".join(map(str, origin))]
    raw = data.tobytes()
    if payload is None:
        payload = gzip.compress(raw) if encoding == "gzip" else raw
    open(path, "wb").write(("\n".join(head) + "\n" + extra + "\n").encode() + payload)

def nifti(path, data, datatype=2, bitpix=8, dim=None, compress=False, truncate=False):
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    d = dim or (3,) + tuple(data.shape[::-1])
    struct.pack_into("<8h", h, 40, *(list(d) + [1] * (8 - len(d))))
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 0.4, 0.5, 0.7, 1, 1, 1, 1)
    struct.pack_into("<ff", h, 108, 352.0, 1.0)
    struct.pack_into("<h", h, 254, 1)
    struct.pack_into("<12f", h, 280, -0.4, 0, 0, 10, 0, -0.5, 0, 20, 0, 0, 0.7, 30)
    h[344:348] = b"n+1\0"
    body = bytes(h) + data.tobytes()
    if compress:
        body = gzip.compress(body)
    if truncate:
        body = body[: len(body) // 2]
    open(path, "wb").write(body)

nrrd("good.nrrd", labels)
nifti("good.nii.gz", labels, compress=True)
nrrd("good.seg.nrrd", labels, encoding="gzip",
     extra="Segment0_Name:=left ventricle\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
           "Segment1_Name:=aorta\nSegment1_LabelValue:=2\nSegment1_Layer:=0\n")
border = labels.copy(); border[0, 10:14, 10:14] = 3
nrrd("border.nrrd", border)
nrrd("float.nrrd", labels.astype(np.float32), type_="float")
nifti("float.nii", labels.astype(np.float32), datatype=16, bitpix=32)
nrrd("flat.nrrd", labels[15], dimension=2, sizes=dims[:2], directions=directions[:2])
nifti("flat.nii", labels[15:16], dim=(3, dims[0], dims[1], 1))
nrrd("truncated.nrrd", labels, encoding="gzip", payload=gzip.compress(labels.tobytes())[:150])
nrrd("corrupt.nrrd", labels, encoding="gzip", payload=b"\x1f\x8b\x08\x00" + bytes(range(256)) * 20)
nifti("truncated.nii.gz", labels, compress=True, truncate=True)
nrrd("short.nrrd", labels, payload=labels.tobytes()[:1000])
nrrd("huge.nrrd", labels, sizes=(60000, 60000, 60000), payload=b"\0" * 100)
nifti("huge.nii", labels[:1], dim=(3, 32000, 32000, 32000))
nrrd("nan.nrrd", labels, directions=[(0.4, 0, 0), (0, float("nan"), 0), (0, 0, 0.7)])
nrrd("far.nrrd", labels, origin=(1e30, 0, 0))
open("huge-spacing.mha", "wb").write(("ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = False\n"
    "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\nElementSpacing = 1e30 1 1\nDimSize = %d %d %d\n"
    "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" % dims).encode() + labels.tobytes())
open("nan.mha", "wb").write(("ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = False\n"
    "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = nan 0 0\nElementSpacing = 1 1 1\nDimSize = %d %d %d\n"
    "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" % dims).encode() + labels.tobytes())
open("notes.nrrd", "w").write("my notes, not an image\n")
EOF

# --- What works -------------------------------------------------------------------------------------
"$bin" mesh --labelmap good.nrrd --label 1 --out lv.vtp >stdout 2>stderr
check "mesh good.nrrd: exit 0" '[ $? -eq 0 ]'
check "the summary names the label, voxel size, faces and volume" \
  'grep -q "label 1 (value 1)" stdout && grep -q "0.4 x 0.5 x 0.7 mm" stdout && grep -q "faces" stdout && grep -q "volume" stdout'
check "the .vtp says SPACE LPS, is closed and holds the ellipsoid's volume" '/usr/bin/python3 - <<EOF
import math
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkFiltersCore import vtkMassProperties
r = vtkXMLPolyDataReader(); r.SetFileName("lv.vtp"); r.Update(); m = r.GetOutput()
assert m.GetFieldData().GetAbstractArray("SPACE").GetValue(0) == "LPS"
v = vtkMassProperties(); v.SetInputData(m); v.Update()
true = 4 / 3 * math.pi * (12 * 0.4) * (9 * 0.5) * (7 * 0.7) - 3 * 2 * 3 * 0.4 * 0.5 * 0.7
assert abs(v.GetVolume() - true) < 0.04 * true, (v.GetVolume(), true)
EOF'
check "no warning for one piece" '[ ! -s stderr ]'
"$bin" mesh --labelmap good.seg.nrrd --label "left ventricle" --out lv.stl --smoothing 0 >stdout 2>stderr
check "mesh by segment name to .stl" '[ $? -eq 0 ] && [ -s lv.stl ] && grep -q "value 1" stdout'
"$bin" mesh --labelmap good.nii.gz --label 2 --out aorta.vtp >stdout 2>stderr
check "mesh from .nii.gz" '[ $? -eq 0 ] && [ -s aorta.vtp ]'
"$bin" mesh --labelmap good.nrrd --label 1 --out lv-decimated.vtp --edge-length 1.2 >stdout 2>stderr
check "--edge-length decimates" '[ $? -eq 0 ] && grep -q "decimated to edges of 1.2" stdout && [ "$(grep -o "^surface: [0-9]*" stdout | grep -o "[0-9]*$")" -lt 2000 ]'
sum=$(md5sum < lv.vtp)
expect_error exists "exists (--force replaces it)" -- "$bin" mesh --labelmap good.nrrd --label 2 --out lv.vtp
check "the existing file survives" '[ "$(md5sum < lv.vtp)" = "$sum" ]'
"$bin" mesh --labelmap good.nrrd --label 2 --out lv.vtp --force >stdout 2>stderr
check "--force replaces it" '[ $? -eq 0 ] && [ "$(md5sum < lv.vtp)" != "$sum" ]'
check "no partial file left" '! ls -a | grep -q partial'

# --- Bad input --------------------------------------------------------------------------------------
M=(mesh --out out.vtp)
expect_error missing "no such file" -- "$bin" "${M[@]}" --labelmap nothere.nrrd --label 1
expect_error not-an-image "not a NRRD file" -- "$bin" "${M[@]}" --labelmap notes.nrrd --label 1
expect_error absent-label "no voxel has this label" -- "$bin" "${M[@]}" --labelmap good.nrrd --label 9
expect_error label-out-of-range "label 99999999999 is out of range" -- "$bin" "${M[@]}" --labelmap good.nrrd --label 99999999999
expect_error border "touches the image border" -- "$bin" "${M[@]}" --labelmap border.nrrd --label 3
expect_error unknown-name "no segment named 'heart' (its segments: 'aorta', 'left ventricle')" -- \
  "$bin" "${M[@]}" --labelmap good.seg.nrrd --label heart
expect_error name-without-segments "names no segments" -- "$bin" "${M[@]}" --labelmap good.nrrd --label aorta
expect_error float-nrrd "floating-point image" -- "$bin" "${M[@]}" --labelmap float.nrrd --label 1
expect_error float-nifti "floating-point image" -- "$bin" "${M[@]}" --labelmap float.nii --label 1
expect_error 2d-nrrd "2-D image" -- "$bin" "${M[@]}" --labelmap flat.nrrd --label 1
expect_error 2d-nifti "2-D image" -- "$bin" "${M[@]}" --labelmap flat.nii --label 1
expect_error truncated-gzip "corrupt or truncated" -- "$bin" "${M[@]}" --labelmap truncated.nrrd --label 1
expect_error corrupt-gzip "corrupt or truncated" -- "$bin" "${M[@]}" --labelmap corrupt.nrrd --label 1
expect_error truncated-nii-gz "corrupt or truncated" -- "$bin" "${M[@]}" --labelmap truncated.nii.gz --label 1
expect_error truncated-raw "corrupt or truncated" -- "$bin" "${M[@]}" --labelmap short.nrrd --label 1
expect_error huge-nrrd "too large: 60000 x 60000 x 60000 voxels would need about" -- \
  "$bin" "${M[@]}" --labelmap huge.nrrd --label 1
expect_error huge-nifti "too large: 32000 x 32000 x 32000 voxels" -- "$bin" "${M[@]}" --labelmap huge.nii --label 1
expect_error nan-directions "not finite" -- "$bin" "${M[@]}" --labelmap nan.nrrd --label 1
expect_error nan-offset "not finite" -- "$bin" "${M[@]}" --labelmap nan.mha --label 1
expect_error far-origin "beyond +-100000 mm" -- "$bin" "${M[@]}" --labelmap far.nrrd --label 1
expect_error huge-spacing "not plausible" -- "$bin" "${M[@]}" --labelmap huge-spacing.mha --label 1
expect_error wrong-extension "must end in .vtp or .stl" -- "$bin" mesh --labelmap good.nrrd --label 1 --out out.ply
expect_error no-label "needs --labelmap, --label and --out" -- "$bin" mesh --labelmap good.nrrd --out out.vtp
expect_error bad-smoothing "--smoothing expects" -- "$bin" "${M[@]}" --labelmap good.nrrd --label 1 --smoothing -3
mkdir -p dir.vtp
expect_error out-is-folder-vtp "is a folder" -- "$bin" mesh --labelmap good.nrrd --label 1 --out dir.vtp --force
expect_error bad-edge-length "--edge-length expects" -- "$bin" "${M[@]}" --labelmap good.nrrd --label 1 --edge-length nan
expect_error out-folder-missing "its folder does not exist" -- "$bin" mesh --labelmap good.nrrd --label 1 --out no/such/out.vtp

# --- run --labelmap: bad input (one line, non-zero exit, no result folder out.run) ------------------------
R=(run --out out.run)
expect_error run-missing "no such file" -- "$bin" "${R[@]}" --labelmap nothere.nrrd --artery-label 1 --root 0,0,0
mkdir -p folder.nrrd
expect_error run-labelmap-folder "folder.nrrd: is a folder, not a labelmap file" -- "$bin" "${R[@]}" --labelmap folder.nrrd --artery-label 1 --root 0,0,0
expect_error run-absent-label "no voxel has this label" -- "$bin" "${R[@]}" --labelmap good.nrrd --artery-label 9 --root 0,0,0
expect_error run-border "touches the image border" -- "$bin" "${R[@]}" --labelmap border.nrrd --artery-label 3 --root 0,0,0
expect_error run-unknown-name "no segment named 'heart'" -- \
  "$bin" "${R[@]}" --labelmap good.seg.nrrd --artery-label heart --root 0,0,0
expect_error run-absent-lv-label "no voxel has this label" -- \
  "$bin" "${R[@]}" --labelmap good.nrrd --artery-label 1 --root 0,0,0 --lv-label 9
expect_error run-float "floating-point image" -- "$bin" "${R[@]}" --labelmap float.nrrd --artery-label 1 --root 0,0,0
expect_error run-label-without-labelmap "need --labelmap SEG" -- "$bin" "${R[@]}" --artery-label 1 --root 0,0,0
expect_error run-labelmap-without-label "--labelmap needs --artery-label or --lv-label" -- \
  "$bin" "${R[@]}" --labelmap good.nrrd --artery a.stl --root 0,0,0
expect_error run-lv-twice "give --lv or --lv-label, not both" -- \
  "$bin" "${R[@]}" --labelmap good.nrrd --artery-label 1 --root 0,0,0 --lv-label 2 --lv lv.stl
expect_error run-scale "--scale and --ras apply to mesh files" -- \
  "$bin" "${R[@]}" --labelmap good.nrrd --artery-label 1 --root 0,0,0 --scale 10
expect_error run-root-first "--root must follow the --artery (or --artery-label)" -- \
  "$bin" "${R[@]}" --labelmap good.nrrd --root 0,0,0 --artery-label 1
expect_error run-no-root "good.nrrd#1: no --root given" -- "$bin" "${R[@]}" --labelmap good.nrrd --artery-label 1
# --- run --aorta-label: an artery rooted at its ostium ---------------------------------------------------
/usr/bin/python3 - <<'EOF' || { echo "FAIL: could not write aorta.nrrd"; exit 1; }
import numpy as np
dims = (60, 30, 30)                                # i, j, k; 0.5 mm voxels, origin (10, 20, 30)
k, j, i = np.meshgrid(*[np.arange(n) for n in dims[::-1]], indexing="ij")
labels = np.zeros(dims[::-1], np.uint8)
labels[3:27, 3:27, 3:15] = 4                                               # the aorta: a block
labels[((j - 15) ** 2 + (k - 15) ** 2 <= 9) & (i >= 15) & (i < 50)] = 1    # a tube leaving it along +i
labels[((j - 6) ** 2 + (k - 24) ** 2 <= 4) & (i >= 30) & (i < 50)] = 5     # a tube apart from it
head = ["NRRD0004", "type: uint8", "dimension: 3", "space: left-posterior-superior", "sizes: 60 30 30",
        "space directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)", "kinds: domain domain domain", "endian: little",
        "encoding: raw", "space origin: (10,20,30)"]
open("aorta.nrrd", "wb").write(("\n".join(head) + "\n\n").encode() + labels.tobytes())
EOF
"$bin" run --labelmap aorta.nrrd --artery-label 1 --aorta-label 4 --out aorta.run >stdout 2>stderr
check "run --aorta-label without --root: exit 0 ($(head -1 stderr))" '[ $? -eq 0 ] && [ -s aorta.run/centerline.vtp ]'
# the contact: the tube's first slice (i = 15, next to the block's last, 14), centred on j = k = 15
check "the automatic root is printed: the tube's first slice at 17.5,27.5,37.5" \
  'grep -q "aorta.nrrd#1: rooted at its ostium on the aorta (label 4) at 17.5,27.5,37.5 (LPS mm)" stdout'
check "summary.json records the automatic root" '/usr/bin/python3 -c "
import json, sys
r = json.load(open(\"aorta.run/summary.json\"))[\"input_labelmaps\"][\"aorta.nrrd#1\"][\"automatic_root\"]
sys.exit(0 if r[\"point_lps\"] == [17.5, 27.5, 37.5] and r[\"contact_voxels\"] == 29 and r[\"places\"] == 1 else 1)"'
"$bin" run --labelmap aorta.nrrd --artery-label 1 --root 20,27.5,37.5 --aorta-label 4 --out aorta.run2 >stdout 2>stderr
check "a --root given wins over the aorta: no automatic root printed" '[ $? -eq 0 ] && ! grep -q "rooted at its ostium" stdout'
expect_error run-apart-from-aorta "label 5 does not touch the aorta's label 4: give this artery's root point instead" -- \
  "$bin" "${R[@]}" --labelmap aorta.nrrd --artery-label 5 --aorta-label 4
expect_error run-absent-aorta "the aorta's label 9 has no voxel" -- \
  "$bin" "${R[@]}" --labelmap aorta.nrrd --artery-label 1 --aorta-label 9
expect_error run-aorta-is-artery "the aorta's label 1 is the artery's label 1" -- \
  "$bin" "${R[@]}" --labelmap aorta.nrrd --artery-label 1 --aorta-label 1
expect_error run-aorta-without-labelmap "--aorta-label need --labelmap SEG" -- \
  "$bin" "${R[@]}" --artery a.stl --root 0,0,0 --aorta-label 4

check "no result folder left" '! ls -a | grep -q -e "^out\.run" -e partial'

echo "cli_labelmap_tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
