#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Sets up, builds, makes the bundled sample case (phantom seed 1: LCA, RCA and LV with ground truth),
# runs Medial-ABC on it from the roots a user would click, asks what is at risk when the LAD is
# obstructed at 30 % of its length, and renders both answers as pictures.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "setting up (Debian packages, build) ..."
bash scripts/setup.sh >/dev/null
sample=build/sample
out=build/sample-result
query=build/sample-query
scene=build/sample-scene
build/bin/medialabc-phantom --seed 1 --force --out "$sample" >/dev/null # build/ is the script's own
truth() { /usr/bin/python3 - "$sample/truth.json" "$@" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
artery = [a for a in t["arteries"] if a["name"] == sys.argv[2]][0]
if len(sys.argv) == 3:
    p = artery["root_click"]
else:
    b = [b for b in artery["branches"] if b["name"] == sys.argv[3]][0]
    p = b["points"][int(float(sys.argv[4]) * (len(b["points"]) - 1))]
print(",".join(repr(v) for v in p))
PY
}
build/bin/medialabc run --artery "$sample/lca.stl" --root "$(truth LCA)" \
                        --artery "$sample/rca.stl" --root "$(truth RCA)" \
                        --lv "$sample/lv.stl" --out "$out" \
                        --obstruction "$(truth LCA LAD 0.3)" --scene "$scene"
build/bin/medialabc query --result "$out" --obstruction "$(truth LCA LAD 0.3)" --out "$query" > "$query.json"
/usr/bin/python3 -c "import json; u = json.load(open('$query.json'))['union']; print('LAD obstructed at 30 %%: %.1f mL of myocardium at risk (%.1f %% of the LV)' % (u['at_risk_volume_mm3'] / 1000, 100 * u['at_risk_fraction']))"
xvfb-run -a /usr/bin/python3 scripts/render_result.py "$out" "$out/centerline.png" --lv "$sample/lv.stl" --view y
xvfb-run -a /usr/bin/python3 scripts/render_territories.py "$out" "$query" "$query/at_risk.png"
echo "sample case: $sample (meshes + truth.json)"
echo "results:     $out (centerline.vtp, arteries.vtp, lv_territories.vtu/.vtp, segments.tsv, summary.json, centerline.png)"
echo "query:       $query (at_risk.vtu, query.json, at_risk.png)"
echo "3D Slicer:   $scene/Scene.mrml (the same case and answer as a Slicer 5 scene: File > Add Data)"
