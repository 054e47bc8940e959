# SPDX-License-Identifier: AGPL-3.0-or-later
"""Step 1 of a case: check case.json against the schema and the folder.

    python3 validate_case.py CASE_FOLDER OUT.json

Writes {"case", "folder", "run_args", "query": bool, "spec"} or {"case", "error": "case.json: ..."};
exits 0 either way (a bad case is a row, not a failed job).
"""
import os
import sys

import casefile


def main(folder, out):
    name = os.path.basename(os.path.normpath(folder))
    try:
        case = casefile.load_case(folder)
        casefile.validate(case)
        record = {"case": name, "folder": os.path.abspath(folder), "spec": case,
                  "run_args": casefile.run_arguments(folder, case)}
    except casefile.CaseError as error:
        record = {"case": name, "error": casefile.one_line(error)}
    except Exception as error:  # noqa: BLE001 -- untrusted input: a bug here must still cost one row only
        record = {"case": name, "error": "case.json: unexpected %s: %s" % (type(error).__name__, casefile.one_line(error))}
    casefile.write_json(out, record)


if __name__ == "__main__":
    main(*sys.argv[1:3])
