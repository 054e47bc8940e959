#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Writes the scenes validate_scene.py checks: usage: make_scene.sh BIN_DIR PHANTOM_DIR WORK_DIR
#   WORK_DIR/scene      `medialabc run` on the phantom (LCA, RCA, LV, an LAD obstruction) with --scene
#   WORK_DIR/continued  `medialabc run --from-scene WORK_DIR/scene --delta-min 2` with --scene
set -euo pipefail
bin=$1/medialabc; phantom=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
point() { /usr/bin/python3 - "$phantom/truth.json" "$@" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
a = t["arteries"][int(sys.argv[2])]
if len(sys.argv) == 3:
    p = a["root_click"]
else:
    b = [b for b in a["branches"] if b["name"] == sys.argv[3]][0]
    p = b["points"][len(b["points"]) // 3]
print(",".join(repr(v) for v in p))
PY
}
"$bin" run --artery "$phantom/lca.stl" --root "$(point 0)" --artery "$phantom/rca.stl" --root "$(point 1)" \
           --lv "$phantom/lv.stl" --obstruction "$(point 0 LAD)" --scene "$work/scene"
"$bin" run --from-scene "$work/scene" --delta-min 2 --scene "$work/continued"
