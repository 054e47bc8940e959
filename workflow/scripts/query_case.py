# SPDX-License-Identifier: AGPL-3.0-or-later
"""Step 3 of a case: `medialabc query` for the case's obstructions, each and their union.

    python3 query_case.py VALIDATED.json RUN.json QUERY_DIR OUT.json

Writes {"obstructions": [{"at_risk_volume_mm3", "at_risk_fraction", "segment"}...], "union": {...}}
(the union has no segment when several are hit; empty without obstructions) or {"error": "query: ..."}; exits 0 either way.
"""
import json
import subprocess
import sys

import casefile


def main(validated, run, query_dir, out):
    case, ran = casefile.read_json(validated), casefile.read_json(run)
    if "error" in case or "error" in ran:
        casefile.write_json(out, {"error": case.get("error") or ran["error"]})
        return
    args = casefile.query_arguments(case["spec"], ran["result"], query_dir)
    if args is None:
        casefile.write_json(out, {"obstructions": [], "union": None})
        return
    answer = subprocess.run(["medialabc"] + args, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if answer.returncode != 0:
        message = casefile.one_line(answer.stderr) or "medialabc query exited with status %d" % answer.returncode
        casefile.write_json(out, {"error": "query: " + message})
        return
    try:
        result = json.loads(answer.stdout)
        keep = ("at_risk_volume_mm3", "at_risk_fraction")
        record = {"obstructions": [{k: o[k] for k in keep + ("segment",)} for o in result["obstructions"]],
                  "union": {k: result["union"][k] for k in keep}}
    except (ValueError, KeyError, TypeError) as error:
        record = {"error": "query: unreadable answer: %s" % casefile.one_line(error)}
    casefile.write_json(out, record)


if __name__ == "__main__":
    main(*sys.argv[1:5])
