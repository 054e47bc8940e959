# SPDX-License-Identifier: AGPL-3.0-or-later
"""The cohort table: one row per case from its step files (cases/CASE/{validated,run,query,report}.json).

    python3 collect.py COHORT.tsv REPORT.json...

Writes COHORT.tsv and COHORT.schema.tsv (columnName, type, unitLabel, description, as segments.schema.tsv).
A case's `error` is the first step's error line; its other columns are then empty.
"""
import csv
import os
import sys

import casefile

FIXED = [("case", "string", "", "the case folder's name"),
         ("error", "string", "", "empty, or the one line of the step that failed (case.json:, run:, query:, report:)"),
         ("arteries", "int", "", "arteries in the case"),
         ("segments", "int", "", "segments of the medial axis, all arteries"),
         ("segments_by_artery", "string", "", "segments per artery, comma-separated, in case.json's order"),
         ("lv_volume_ml", "double", "mL", "volume of the LV myocardium (its tetrahedralization)"),
         ("obstructions", "int", "", "obstructions queried"),
         ("at_risk_ml", "double", "mL", "myocardium at risk behind all the obstructions together (their union)"),
         ("at_risk_fraction", "double", "", "at_risk_ml over lv_volume_ml")]
TAIL = [("delta_min_mm", "string", "mm", "delta_min used per artery, comma-separated"),
        ("theta_max_deg", "string", "deg", "theta_max used per artery, comma-separated"),
        ("run_seconds", "double", "s", "wall time of medialabc run"),
        ("version", "string", "", "medialabc --version, or the workflow's source-tree project version"),
        ("report", "string", "", "the report folder, or why there is none")]


def joined(values):
    return ",".join("" if v is None else repr(v) for v in values)


def row_of(case_dir, case_name):
    steps = {}
    for step in ("validated", "run", "query", "report"):
        try:
            steps[step] = casefile.read_json(os.path.join(case_dir, step + ".json"))
        except (OSError, ValueError) as error:
            steps[step] = {"error": "%s.json unreadable: %s" % (step, casefile.one_line(error))}
    row = {"case": case_name}
    error = next((steps[s]["error"] for s in ("validated", "run", "query", "report") if "error" in steps[s]), "")
    row["report"] = steps["report"].get("report") or steps["report"].get("skipped", "")
    run, query = steps["run"], steps["query"]
    if "version" in run:
        row["version"] = run["version"]
    if "seconds" in run:
        row["run_seconds"] = "%.3f" % run["seconds"]
    if error and not error.startswith("report:"):
        row["error"] = error
        return row, 0
    row["error"] = error
    summary = run["summary"]
    row.update(arteries=len(summary["segments_by_artery"]), segments=sum(summary["segments_by_artery"]),
               segments_by_artery=",".join(map(str, summary["segments_by_artery"])),
               delta_min_mm=joined(summary["delta_min_mm"]), theta_max_deg=joined(summary["theta_max_deg"]))
    if summary.get("lv_volume_mm3") is not None:
        row["lv_volume_ml"] = repr(summary["lv_volume_mm3"] / 1000)
    row["obstructions"] = len(query["obstructions"])
    if query["union"]:
        row["at_risk_ml"] = repr(query["union"]["at_risk_volume_mm3"] / 1000)
        row["at_risk_fraction"] = repr(query["union"]["at_risk_fraction"])
    for i, o in enumerate(query["obstructions"], 1):
        row["obstruction_%d_at_risk_ml" % i] = repr(o["at_risk_volume_mm3"] / 1000)
        row["obstruction_%d_at_risk_fraction" % i] = repr(o["at_risk_fraction"])
    return row, len(query["obstructions"])


def main(table, reports):
    rows, most = [], 0
    for report in reports:
        case_dir = os.path.dirname(report)
        row, n = row_of(case_dir, os.path.basename(case_dir))
        rows.append(row)
        most = max(most, n)
    rows.sort(key=lambda r: r["case"])
    per_obstruction = []
    for i in range(1, most + 1):
        per_obstruction += [("obstruction_%d_at_risk_ml" % i, "double", "mL", "myocardium at risk behind obstruction %d alone" % i),
                            ("obstruction_%d_at_risk_fraction" % i, "double", "", "its fraction of the LV")]
    columns = FIXED + per_obstruction + TAIL
    tmp = table + ".tmp-%d" % os.getpid()
    with open(tmp, "w", newline="") as f:
        # No quoting: no cell holds a tab or a line break (one_line, printable case names), so a quote
        # character is text, as in segments.tsv.
        out = csv.DictWriter(f, [c[0] for c in columns], delimiter="\t", restval="", lineterminator="\n",
                             quoting=csv.QUOTE_NONE, quotechar=None)
        out.writeheader()
        out.writerows(rows)
    schema = os.path.splitext(table)[0] + ".schema.tsv"
    with open(schema + ".tmp", "w", newline="") as f:
        out = csv.writer(f, delimiter="\t", lineterminator="\n")
        out.writerow(["columnName", "type", "unitLabel", "description"])
        out.writerows(columns)
    os.replace(schema + ".tmp", schema)
    os.replace(tmp, table)
    failed = sum(1 for r in rows if r["error"])
    print("cohort: %d cases, %d with an error; %s" % (len(rows), failed, os.path.abspath(table)), file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
