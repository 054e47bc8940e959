#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Batch a cohort: every case folder into one TSV table, one row per case and artery.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/batch.py CASES... --out table.tsv
                                                                              [--results DIR] [--delta-min MM]

Each CASE is a case folder, or a folder of case folders. A case folder holds the meshes and either
truth.json (written by medialabc-phantom: arteries[i].file and .root_click, lv.file) or roots.json:

    {"arteries": [{"file": "lca.stl", "roots": [[x, y, z]]}, {"file": "rca.stl", "roots": [[x, y, z]]}],
     "lv": "lv.stl", "obstructions": [[x, y, z]]}

(points LPS mm; "obstructions" optional, and they need "lv"; their union's at-risk volume is the case's,
repeated on each of its artery rows). A case that fails gets one row with its error message, and the
exit status is then 1; the other cases still run. --results DIR also writes each case's result folder
(the one `medialabc run` writes) to DIR/CASE.
"""
import argparse
import csv
import json
import os
import sys

import medialabc

COLUMNS = ["case", "artery", "file", "segments", "delta_min_mm", "theta_max_deg", "territory_volume_mm3",
           "territory_fraction", "lv_volume_mm3", "at_risk_volume_mm3", "at_risk_fraction", "error"]


def case_inputs(folder):
    """(arteries [(file, roots)], lv file, obstructions) of a case folder."""
    roots_file, truth_file = os.path.join(folder, "roots.json"), os.path.join(folder, "truth.json")
    if os.path.isfile(roots_file):
        with open(roots_file) as f:
            spec = json.load(f)
        arteries = [(a["file"], a["roots"]) for a in spec["arteries"]]
        return arteries, spec.get("lv"), spec.get("obstructions", [])
    with open(truth_file) as f:
        truth = json.load(f)
    return [(a["file"], [a["root_click"]]) for a in truth["arteries"]], truth["lv"]["file"], []


def is_case(folder):
    return any(os.path.isfile(os.path.join(folder, n)) for n in ("roots.json", "truth.json"))


def run_case(folder, delta_min, results):
    name = os.path.basename(os.path.normpath(folder))
    arteries, lv, obstructions = case_inputs(folder)
    session = medialabc.Session()
    for file, roots in arteries:
        session.add_artery(os.path.join(folder, file), roots=roots)
    if lv:
        session.set_lv(os.path.join(folder, lv))
    if delta_min is not None:
        session.logic.SetDeltaMin(delta_min)
    session.run()
    if obstructions and not lv:
        raise medialabc.MedialABCError(os.path.join(folder, "roots.json") + ": obstructions need an \"lv\"")
    risk = session.query_at_risk(obstructions) if obstructions else (None, None)
    if results:
        session.write_results(os.path.join(results, name))
    table = session.segments()
    rows = []
    for a, (file, _) in enumerate(arteries):
        mine = table["ArteryId"] == a
        row = {"case": name, "artery": a, "file": file, "segments": session.GetNumberOfSegments(a),
               "delta_min_mm": session.GetDeltaMinUsed(a), "theta_max_deg": session.GetThetaMaxUsed(a)}
        if lv:
            row.update(territory_volume_mm3=table["TerritoryVolume_mm3"][mine].sum(),
                       territory_fraction=table["TerritoryFraction"][mine].sum(), lv_volume_mm3=session.GetLVVolume())
        if risk[0] is not None:
            row.update(at_risk_volume_mm3=risk[0], at_risk_fraction=risk[1])
        rows.append(row)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="+", help="case folders, or folders of case folders")
    parser.add_argument("--out", required=True, help="the TSV table to write")
    parser.add_argument("--results", help="also write each case's result folder here")
    parser.add_argument("--delta-min", type=float, help="delta_min in mm (default: auto)")
    args = parser.parse_args()

    folders = []
    for c in args.cases:
        if is_case(c):
            folders.append(c)
        else:
            folders += sorted(os.path.join(c, d) for d in os.listdir(c) if is_case(os.path.join(c, d)))
    if not folders:
        sys.exit("batch: no case folders (with truth.json or roots.json) in %s" % " ".join(args.cases))
    if args.results:
        os.makedirs(args.results, exist_ok=True)

    failed = 0
    with open(args.out, "w", newline="") as f:
        out = csv.DictWriter(f, COLUMNS, delimiter="\t", restval="", lineterminator="\n")
        out.writeheader()
        for folder in folders:
            try:
                rows = run_case(folder, args.delta_min, args.results)
            except (RuntimeError, OSError, KeyError, ValueError) as error:
                failed += 1
                rows = [{"case": os.path.basename(os.path.normpath(folder)), "error": str(error).replace("\t", " ")}]
                print("batch: %s: %s" % (folder, error), file=sys.stderr)
            out.writerows(rows)
            f.flush()
            print("batch: %s done" % folder, file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
