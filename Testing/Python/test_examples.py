# SPDX-License-Identifier: AGPL-3.0-or-later
"""The examples run as documented, so they cannot rot: the batch script on two phantom seeds (plus a
roots.json case and a broken one), and the one-case session."""
import csv
import json
import os
import subprocess
import sys

import pytest

from conftest import branch, expected_segments, load_truth, phantom_dir

EXAMPLES = os.environ.get("MEDIALABC_EXAMPLES_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Examples"))


def example(script, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)],
                          capture_output=True, text=True, timeout=900, env=os.environ.copy())


def roots_case(folder, source, roots, obstructions):
    """A case folder in the roots.json form over the meshes of phantom `source`."""
    os.makedirs(folder)
    truth = load_truth(source)
    for name in [a["file"] for a in truth["arteries"]] + [truth["lv"]["file"]]:
        os.symlink(os.path.join(os.path.abspath(source), name), os.path.join(folder, name))
    spec = {"arteries": [{"file": a["file"], "roots": [r]} for a, r in zip(truth["arteries"], roots)],
            "lv": truth["lv"]["file"], "obstructions": obstructions}
    with open(os.path.join(folder, "roots.json"), "w") as f:
        json.dump(spec, f)


def test_batch_processes_a_cohort_into_one_table(tmp_path):
    seeds = {"seed1": phantom_dir(1), "seed2": phantom_dir(2)}
    truth2 = load_truth(seeds["seed2"])
    lad = branch(truth2, 0, "LAD")["points"]
    clicks = [a["root_click"] for a in truth2["arteries"]]
    cohort = tmp_path / "cohort"
    roots_case(str(cohort / "seed2-roots"), seeds["seed2"], clicks, [lad[len(lad) * 3 // 10]])
    roots_case(str(cohort / "seed2-badroot"), seeds["seed2"], [[c + 500 for c in clicks[0]], clicks[1]], [])
    table, results = tmp_path / "table.tsv", tmp_path / "results"

    run = example("batch.py", seeds["seed1"], seeds["seed2"], cohort, "--out", table, "--results", results)
    assert run.returncode == 1, run.stderr  # the broken case fails, the others still run
    with open(table) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    by_case = {}
    for row in rows:
        by_case.setdefault(row["case"], []).append(row)
    assert sorted(by_case) == ["seed1", "seed2", "seed2-badroot", "seed2-roots"]

    (bad,) = by_case["seed2-badroot"]
    assert "root point" in bad["error"] and "mm from the artery" in bad["error"]
    for case in ("seed1", "seed2", "seed2-roots"):
        truth = load_truth(seeds[case.split("-")[0]])
        case_rows = by_case[case]
        assert [r["error"] for r in case_rows] == ["", ""]
        assert [int(r["segments"]) for r in case_rows] == [expected_segments(a) for a in truth["arteries"]]
        assert sum(float(r["territory_fraction"]) for r in case_rows) == pytest.approx(1.0, abs=1e-6)
        assert (results / case / "segments.tsv").is_file()
    assert not (results / "seed2-badroot").exists()
    # The same meshes and roots give the same table, whichever form the case takes.
    for a, b in zip(by_case["seed2"], by_case["seed2-roots"]):
        assert a["segments"] == b["segments"] and a["territory_volume_mm3"] == b["territory_volume_mm3"]
    at_risk = float(by_case["seed2-roots"][0]["at_risk_volume_mm3"])
    assert at_risk > 0

    # The one-case session on seed 2 obstructs the same LAD point by default: the same volume.
    one = example("run_case.py", seeds["seed2"])
    assert one.returncode == 0, one.stderr
    printed = [line for line in one.stdout.splitlines() if line.startswith("myocardium at risk: ")]
    assert len(printed) == 1, one.stdout
    assert float(printed[0].split()[3]) == pytest.approx(at_risk / 1000, abs=0.051)
