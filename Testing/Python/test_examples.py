# SPDX-License-Identifier: AGPL-3.0-or-later
"""The examples run as documented, so they cannot rot: the batch script (the cohort workflow) on two
phantom seeds and a broken case, and the one-case session."""
import csv
import json
import os
import subprocess
import sys

import pytest

from conftest import bin_path, branch, expected_segments, load_truth, phantom_dir

EXAMPLES = os.environ.get("MEDIALABC_EXAMPLES_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Examples"))


def example(script, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)],
                          capture_output=True, text=True, timeout=900, env=os.environ.copy())


def phantom_case(folder, source, roots, obstructions):
    """A case folder (case.json, workflow/schemas/case.schema.json) over the meshes of phantom `source`."""
    os.makedirs(folder)
    truth = load_truth(source)
    for name in [a["file"] for a in truth["arteries"]] + [truth["lv"]["file"]]:
        os.symlink(os.path.join(os.path.abspath(source), name), os.path.join(folder, name))
    spec = {"arteries": [{"mesh": a["file"], "roots": [r]} for a, r in zip(truth["arteries"], roots)],
            "lv": truth["lv"]["file"], "obstructions": obstructions}
    with open(os.path.join(folder, "case.json"), "w") as f:
        json.dump(spec, f)


def test_batch_runs_the_cohort_workflow_into_one_table(tmp_path):
    seeds = {"seed1": phantom_dir(1), "seed2": phantom_dir(2)}
    truth2 = load_truth(seeds["seed2"])
    lad = branch(truth2, 0, "LAD")["points"]
    cohort = tmp_path / "cohort"
    for case, folder in seeds.items():
        phantom_case(str(cohort / case), folder, [a["root_click"] for a in load_truth(folder)["arteries"]],
                     [lad[len(lad) * 3 // 10]] if case == "seed2" else [])
    clicks = [a["root_click"] for a in truth2["arteries"]]
    phantom_case(str(cohort / "seed2-badroot"), seeds["seed2"], [[c + 500 for c in clicks[0]], clicks[1]], [])
    results = tmp_path / "results"

    env = dict(os.environ, PATH=os.path.abspath(bin_path("")) + os.pathsep + os.environ.get("PATH", ""))
    run = subprocess.run([sys.executable, os.path.join(EXAMPLES, "batch.py"), cohort, results, "--cores", "2"],
                         capture_output=True, text=True, timeout=900, env=env)
    assert run.returncode == 1, run.stderr  # the broken case fails, the others still run
    with open(results / "cohort.tsv") as f:
        by_case = {r["case"]: r for r in csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE)}
    assert sorted(by_case) == ["seed1", "seed2", "seed2-badroot"]

    bad = by_case["seed2-badroot"]
    assert "root point" in bad["error"] and "mm from the artery" in bad["error"]
    assert "batch: seed2-badroot: run: " in run.stderr
    for case in ("seed1", "seed2"):
        truth = load_truth(seeds[case])
        row = by_case[case]
        assert row["error"] == ""
        assert row["segments_by_artery"] == ",".join(str(expected_segments(a)) for a in truth["arteries"])
        with open(results / "cases" / case / "result" / "segments.tsv") as f:
            fractions = [float(r["TerritoryFraction"]) for r in csv.DictReader(f, delimiter="\t")]
        assert sum(fractions) == pytest.approx(1.0, abs=1e-6)
    assert not (results / "cases" / "seed2-badroot" / "result").exists()
    at_risk = float(by_case["seed2"]["at_risk_ml"]) * 1000
    assert at_risk > 0 and by_case["seed1"]["at_risk_ml"] == ""

    # The one-case session on seed 2 obstructs the same LAD point by default: the same volume.
    one = example("run_case.py", seeds["seed2"])
    assert one.returncode == 0, one.stderr
    printed = [line for line in one.stdout.splitlines() if line.startswith("myocardium at risk: ")]
    assert len(printed) == 1, one.stdout
    assert float(printed[0].split()[3]) == pytest.approx(at_risk / 1000, abs=0.051)
