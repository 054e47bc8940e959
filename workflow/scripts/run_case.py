# SPDX-License-Identifier: AGPL-3.0-or-later
"""Step 2 of a case: `medialabc run` (found on PATH) into RESULT_DIR.

    python3 run_case.py VALIDATED.json RESULT_DIR OUT.json

Writes {"seconds", "version", "result", "summary": {...}} or {"error": "run: ..."}; exits 0 either way.
"""
import os
import subprocess
import sys
import time

import casefile


def program_version():
    """`medialabc --version`, or, while medialabc has none, the project version of the source tree
    this workflow belongs to (which may differ from the binary on PATH: the value says so)."""
    try:
        answer = subprocess.run(["medialabc", "--version"], capture_output=True, text=True, timeout=60)
        if answer.returncode == 0 and answer.stdout.strip():
            return casefile.one_line(answer.stdout, 100)
    except (OSError, subprocess.TimeoutExpired):
        pass
    cmake = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "CMakeLists.txt")
    try:
        with open(cmake) as f:
            for line in f:
                if line.startswith("project(MedialABC VERSION "):
                    return line.split()[2] + " (source tree)"
    except OSError:
        pass
    return "unknown"


def summary_of(result):
    summary = casefile.read_json(os.path.join(result, "summary.json"))
    arteries = summary["arteries"]
    lv = summary.get("lv") or {}
    return {"segments_by_artery": [a["segments"] if isinstance(a["segments"], int) else len(a["segments"])
                                   for a in arteries],
            "delta_min_mm": [a.get("thresholds", {}).get("delta_min") for a in arteries],
            "theta_max_deg": [a.get("thresholds", {}).get("theta_max_deg") for a in arteries],
            "lv_volume_mm3": lv.get("volume_mm3"), "total_ms": summary.get("total_ms")}


def main(validated, result, out):
    case = casefile.read_json(validated)
    if "error" in case:
        casefile.write_json(out, {"error": case["error"]})
        return
    record = {"version": program_version(), "result": os.path.abspath(result)}
    start = time.monotonic()
    try:
        answer = subprocess.run(["medialabc"] + case["run_args"] + ["--out", result, "--quiet"],
                                capture_output=True, text=True, stdin=subprocess.DEVNULL)
    except OSError as error:
        casefile.write_json(out, {"error": "run: medialabc: %s (is it on PATH?)" % error.strerror})
        return
    record["seconds"] = time.monotonic() - start
    if answer.returncode != 0:
        if answer.returncode < 0:
            message = "medialabc killed by signal %d" % -answer.returncode
        else:
            message = casefile.one_line(answer.stderr) or "medialabc exited with status %d" % answer.returncode
        record["error"] = "run: " + message
    else:
        try:
            record["summary"] = summary_of(result)
        except (OSError, ValueError, KeyError, TypeError) as error:
            record["error"] = "run: %s/summary.json unreadable: %s" % (result, casefile.one_line(error))
    casefile.write_json(out, record)


if __name__ == "__main__":
    main(*sys.argv[1:4])
