# SPDX-License-Identifier: AGPL-3.0-or-later
"""The cohort workflow on six phantom cases (issue 18): four good ones (one with spaces in its name),
one with an empty artery file and one with a malformed case.json. One row per case, the two bad ones
with their error lines, the good ones' volumes those of `medialabc run` + `query` by hand; a second
call runs no job; touching one case's mesh reruns only that case and the collection."""
import json
import os
import subprocess

import pytest

from cohort_cases import branch_point, jobs_planned, phantom_case, read_table, snakemake, truth_of, write_case

GOOD = {  # case: (phantom, obstructed branches, case options)
    "seed1": ("seed1", ["LAD"], None),
    "seed2": ("seed2", ["LAD", "RCA"], {"delta_min": "auto", "assignment": "nearest"}),
    "seed 3 with spaces": ("seed3", ["LCX"], {"theta_max_percentile": 95}),
    "varied-seed1": ("varied-seed1", [], None),
}


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    root = tmp_path_factory.mktemp("cohort")
    cases, results = root / "cases", root / "results"
    specs = {}
    for name, (phantom, branches, options) in GOOD.items():
        truth = truth_of(phantom)
        specs[name] = phantom_case(str(cases / name), phantom, [branch_point(truth, b) for b in branches],
                                   options, copy=(name == "seed1"))
    phantom_case(str(cases / "empty-artery"), "seed2")
    os.remove(cases / "empty-artery" / "lca.stl")
    (cases / "empty-artery" / "lca.stl").write_bytes(b"")
    write_case(str(cases / "malformed"), text='{"arteries": [{"mesh": "lca.stl", "roots": [[1, 2, 3]]}, ')
    (cases / "not-a-case").mkdir()  # no case.json: not a case
    first = snakemake(cases, results)
    return cases, results, specs, first


def by_hand(case_dir, spec, out):
    """`medialabc run` + `medialabc query` as a user types them on the same case."""
    args = ["medialabc", "run"]
    for a in spec["arteries"]:
        args += ["--artery", os.path.join(case_dir, a["mesh"])]
        for r in a["roots"]:
            args += ["--root", ",".join(map(repr, r))]
    args += ["--lv", os.path.join(case_dir, spec["lv"])]
    options = spec.get("options", {})
    if "delta_min" in options:
        args += ["--delta-min", str(options["delta_min"])]
    if "assignment" in options:
        args += ["--assignment", options["assignment"]]
    if "theta_max_percentile" in options:
        args += ["--theta-max-percentile", str(options["theta_max_percentile"])]
    run = subprocess.run(args + ["--out", out], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if not spec["obstructions"]:
        return summary, None
    args = ["medialabc", "query", "--result", out]
    for p in spec["obstructions"]:
        args += ["--obstruction", ",".join(map(repr, p))]
    query = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert query.returncode == 0, query.stderr
    return summary, json.loads(query.stdout)


def test_one_row_per_case_and_the_bad_ones_carry_their_errors(cohort):
    cases, results, _, first = cohort
    assert first.returncode == 0, first.stderr
    table = read_table(results / "cohort.tsv")
    assert sorted(table) == sorted(list(GOOD) + ["empty-artery", "malformed"])
    assert table["malformed"]["error"].startswith("case.json: not valid JSON")
    assert table["empty-artery"]["error"].startswith("run: ") and "lca.stl" in table["empty-artery"]["error"]
    for bad in ("malformed", "empty-artery"):
        assert table[bad]["at_risk_ml"] == "" and table[bad]["segments"] == ""
    assert not (results / "cases" / "empty-artery" / "result").exists()  # medialabc left no result folder
    for name in GOOD:
        assert table[name]["error"] == "", table[name]
        assert table[name]["version"]
        assert float(table[name]["run_seconds"]) > 0
        assert (results / "cases" / name / "result" / "summary.json").is_file()
    with open(results / "cohort.schema.tsv") as f:
        described = [line.split("\t")[0] for line in f.read().splitlines()[1:]]
    with open(results / "cohort.tsv") as f:
        assert f.readline().rstrip("\n").split("\t") == described
    assert "obstruction_2_at_risk_ml" in described  # seed2 has two obstructions
    png = (results / "cohort.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000


def test_the_volumes_are_those_of_medialabc_run_and_query_by_hand(cohort, tmp_path):
    cases, results, specs, _ = cohort
    table = read_table(results / "cohort.tsv")
    for i, (name, spec) in enumerate(specs.items()):
        summary, query = by_hand(str(cases / name), spec, str(tmp_path / ("hand%d" % i)))
        row = table[name]
        segments = [a["segments"] for a in summary["arteries"]]
        assert row["segments_by_artery"] == ",".join(map(str, segments)) and int(row["segments"]) == sum(segments)
        assert float(row["lv_volume_ml"]) == pytest.approx(summary["lv"]["volume_mm3"] / 1000, rel=1e-12)
        assert int(row["obstructions"]) == len(spec["obstructions"])
        if query is None:
            assert row["at_risk_ml"] == "" and row["at_risk_fraction"] == ""
            continue
        assert float(row["at_risk_ml"]) == pytest.approx(query["union"]["at_risk_volume_mm3"] / 1000, rel=1e-12)
        assert float(row["at_risk_fraction"]) == pytest.approx(query["union"]["at_risk_fraction"], rel=1e-12)
        assert 0 < float(row["at_risk_fraction"]) < 1
        for k, o in enumerate(query["obstructions"], 1):
            assert float(row["obstruction_%d_at_risk_ml" % k]) == pytest.approx(o["at_risk_volume_mm3"] / 1000, rel=1e-12)


def test_a_second_call_runs_nothing_and_a_touched_mesh_reruns_only_its_case(cohort):
    cases, results, _, _ = cohort
    assert jobs_planned(cases, results) == {}
    before = {name: os.path.getmtime(results / "cases" / name / "run.json") for name in list(GOOD) + ["empty-artery"]}
    again = snakemake(cases, results)
    assert again.returncode == 0 and "Nothing to be done" in again.stdout + again.stderr, again.stderr

    os.utime(cases / "seed1" / "lca.stl")  # a copy, not a link: the phantom itself stays untouched
    assert jobs_planned(cases, results) == {"all": 1, "validate": 1, "run": 1, "query": 1, "report": 1,
                                            "collect": 1, "plot": 1}
    table_before = read_table(results / "cohort.tsv")
    rerun = snakemake(cases, results)
    assert rerun.returncode == 0, rerun.stderr
    after = {name: os.path.getmtime(results / "cases" / name / "run.json") for name in before}
    assert [n for n in before if after[n] != before[n]] == ["seed1"]
    table_after = read_table(results / "cohort.tsv")
    for name in table_before:  # the same answers, but seed1's run time
        keep = {k: v for k, v in table_before[name].items() if k != "run_seconds"}
        assert keep == {k: v for k, v in table_after[name].items() if k != "run_seconds"}
    assert jobs_planned(cases, results) == {}
