#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Batch a cohort: the Snakemake workflow (workflow/Snakefile) on a folder of case folders.

    /usr/bin/python3 Examples/batch.py CASES_DIR RESULTS_DIR [--cores N] [--profile DIR] [SNAKEMAKE_ARG ...]

is `snakemake --snakefile workflow/Snakefile --cores N --config cases=CASES_DIR results=RESULTS_DIR`
(started in RESULTS_DIR, so that Snakemake's log lands there), then a line per failed case. Each case
folder holds case.json (workflow/schemas/case.schema.json) and its meshes:

    {"arteries": [{"mesh": "lca.stl", "roots": [[x, y, z]]}, {"mesh": "rca.stl", "roots": [[x, y, z]]}],
     "lv": "lv.stl", "obstructions": [[x, y, z]], "options": {"delta_min": 1.5}}

The table is RESULTS_DIR/cohort.tsv (one row per case, + cohort.schema.tsv), the plot cohort.png, each
case's result folder RESULTS_DIR/cases/CASE/result. medialabc must be on PATH. Exit status: Snakemake's
when it fails, else 1 when a case has an error (the others still ran), else 0.
"""
import argparse
import csv
import os
import subprocess
import sys

SNAKEFILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow", "Snakefile")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", help="the folder of case folders")
    parser.add_argument("results", help="the results folder (created; other files in it stay)")
    parser.add_argument("--cores", type=int, default=os.cpu_count() or 1, help="local cores (default: all)")
    parser.add_argument("--profile", help="a Snakemake profile, e.g. workflow/profiles/slurm")
    args, snakemake_args = parser.parse_known_args()

    results = os.path.abspath(args.results)
    os.makedirs(results, exist_ok=True)
    command = ["snakemake", "--snakefile", os.path.abspath(SNAKEFILE), "--cores", str(args.cores)]
    if args.profile:
        command += ["--profile", os.path.abspath(args.profile)]
    command += snakemake_args + ["--config", "cases=" + os.path.abspath(args.cases), "results=" + results]
    try:
        status = subprocess.run(command, cwd=results).returncode
    except OSError as error:
        sys.exit("batch: snakemake: %s (install Debian's snakemake)" % error.strerror)
    if status != 0:
        return status
    table = os.path.join(results, "cohort.tsv")
    if not os.path.isfile(table):  # a dry run
        return 0
    with open(table, newline="") as f:
        failed = [r for r in csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE) if r["error"]]
    for row in failed:
        print("batch: %s: %s" % (row["case"], row["error"]), file=sys.stderr)
    print("batch: %s" % table, file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
