#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Sets up, builds, makes the bundled sample case (phantom seed 1: LCA, RCA and LV with ground truth),
# runs the medial axis on both arteries from the roots a user would click, and renders a picture.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
sample=build/sample
out=build/sample-result
build/bin/medialabc-phantom --seed 1 --out "$sample" >/dev/null
root() { /usr/bin/python3 -c "import json,sys; a=[x for x in json.load(open('$sample/truth.json'))['arteries'] if x['name']==sys.argv[1]][0]; print(','.join(repr(v) for v in a['root_click']))" "$1"; }
build/bin/medialabc run --artery "$sample/lca.stl" --root "$(root LCA)" \
                        --artery "$sample/rca.stl" --root "$(root RCA)" --out "$out"
xvfb-run -a /usr/bin/python3 scripts/render_result.py "$out" "$out/centerline.png" --lv "$sample/lv.stl"
echo "sample case: $sample (meshes + truth.json)"
echo "results:     $out (centerline.vtp, arteries.vtp, segments.tsv, summary.json, centerline.png)"
