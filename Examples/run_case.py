#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""One case in a Python session: load the meshes, set the roots, run, obstruct, print the at-risk volume.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/run_case.py CASE_DIR [X,Y,Z ...]

CASE_DIR is a phantom from `medialabc-phantom --seed N --out CASE_DIR` (lca.stl, rca.stl, lv.stl and
truth.json, whose root clicks are used). Without obstruction points the LAD is obstructed at 30 % of its
length. Coordinates are LPS mm.
"""
import json
import os
import sys

import medialabc


def main(case, obstructions):
    with open(os.path.join(case, "truth.json")) as f:
        truth = json.load(f)
    session = medialabc.Session()
    for artery in truth["arteries"]:
        session.add_artery(os.path.join(case, artery["file"]), roots=[artery["root_click"]])
    session.set_lv(os.path.join(case, truth["lv"]["file"]))
    session.run()
    print("%d segments; LV %.0f mL" % (session.GetNumberOfSegments(), session.GetLVVolume() / 1000))

    if not obstructions:
        lad = next(b for b in truth["arteries"][0]["branches"] if b["name"] == "LAD")["points"]
        obstructions = [lad[len(lad) * 3 // 10]]
    volume, fraction = session.query_at_risk(obstructions)
    print("myocardium at risk: %.1f mL (%.1f %% of the LV)" % (volume / 1000, 100 * fraction))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    points = [[float(c) for c in arg.split(",")] for arg in sys.argv[2:]]
    try:
        main(sys.argv[1], points)
    except RuntimeError as error:  # bad input: the same line `medialabc run` prints
        sys.exit("run_case: %s" % error)
