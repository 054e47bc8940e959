# SPDX-License-Identifier: AGPL-3.0-or-later
"""Step 4 of a case: `medialabc report --result DIR [--obstruction ...] --out REPORT_DIR`, where the
program has a report command (`medialabc report --help` succeeds); otherwise a note.

    python3 report_case.py VALIDATED.json RUN.json REPORT_DIR OUT.json

Writes {"report": REPORT_DIR}, {"skipped": why} or {"error": "report: ..."}; exits 0 either way.
"""
import os
import subprocess
import sys

import casefile


def has_report():
    try:
        return subprocess.run(["medialabc", "report", "--help"], capture_output=True, timeout=60,
                              stdin=subprocess.DEVNULL).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        return False


def main(validated, run, report_dir, out):
    case, ran = casefile.read_json(validated), casefile.read_json(run)
    if "error" in case or "error" in ran:
        casefile.write_json(out, {"skipped": "no result"})
        return
    if not has_report():
        casefile.write_json(out, {"skipped": "this medialabc has no report command"})
        return
    args = ["report", "--result", ran["result"]]
    for point in case["spec"].get("obstructions", []):
        args += ["--obstruction", casefile.point_arg(point)]
    if case["spec"].get("options", {}).get("ras"):
        args.append("--ras")
    report_dir = os.path.abspath(report_dir)
    answer = subprocess.run(["medialabc"] + args + ["--out", report_dir], capture_output=True, text=True,
                            stdin=subprocess.DEVNULL)
    if answer.returncode != 0:
        message = casefile.one_line(answer.stderr) or "medialabc report exited with status %d" % answer.returncode
        casefile.write_json(out, {"error": "report: " + message})
    else:
        casefile.write_json(out, {"report": report_dir})


if __name__ == "__main__":
    main(*sys.argv[1:5])
