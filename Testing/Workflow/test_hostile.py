# SPDX-License-Identifier: AGPL-3.0-or-later
"""The cohort workflow on hostile cases: each is one row with its error (or a clear refusal), the
workflow exits 0, and a user's files in RESULTS_DIR stay."""
import json
import os
import sys

import pytest

from cohort_cases import WORKFLOW, phantom_case, read_table, snakemake, truth_of, write_case

sys.path.insert(0, os.path.join(WORKFLOW, "scripts"))
import casefile  # noqa: E402


def mesh_case(**changes):
    spec = {"arteries": [{"mesh": "lca.stl", "roots": [[1.0, 2.0, 3.0]]}], "lv": "lv.stl", "obstructions": []}
    spec.update(changes)
    return spec


EXPECTED = {  # case: the start of its error line
    "huge": "case.json: 52428800 bytes, over the 1048576-byte limit",
    "deep": "case.json: nested too deeply",
    "deep but parsed": "case.json: options: Additional properties are not allowed",
    "escape": "case.json: '../../etc/passwd' is outside the case folder",
    "absolute": "case.json: '/etc/passwd' is outside the case folder",
    "nan root": "case.json: not valid JSON: NaN is not a number",
    "infinite root": "case.json: not valid JSON: 1e999 is not a finite number",
    "missing mesh": "case.json: 'nothere.stl' is not a file in the case folder",
    "not an object": "case.json: (top level): not an object",
    "not utf8": "case.json: not UTF-8",
    "unknown option": "case.json: options: Additional properties are not allowed ('sensitivity' was unexpected)",
    "both thresholds": "case.json: options: theta_max and theta_max_percentile exclude each other",
    "obstruction without lv": "case.json: obstructions need an LV",
    "old artery form": "case.json: arteries/0: ",
    "user result folder": "run: ",
}


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    root = tmp_path_factory.mktemp("hostile")
    cases, results = root / "cases", root / "results"
    write_case(str(cases / "huge"), text='{"arteries": []' + " " * (50 * 1024 * 1024 - 16) + "}")
    write_case(str(cases / "deep"), text="[" * 200000 + "]" * 200000)
    write_case(str(cases / "deep but parsed"), mesh_case(options={"x": json.loads("[" * 200 + "]" * 200)}))
    write_case(str(cases / "escape"), mesh_case(arteries=[{"mesh": "../../etc/passwd", "roots": [[1, 2, 3]]}]))
    write_case(str(cases / "absolute"), mesh_case(lv="/etc/passwd"))
    write_case(str(cases / "nan root"), text='{"arteries": [{"mesh": "lca.stl", "roots": [[NaN, 0, 0]]}]}')
    write_case(str(cases / "infinite root"), text='{"arteries": [{"mesh": "lca.stl", "roots": [[1e999, 0, 0]]}]}')
    write_case(str(cases / "missing mesh"), mesh_case(arteries=[{"mesh": "nothere.stl", "roots": [[1, 2, 3]]}]))
    write_case(str(cases / "not an object"), text="[1, 2]")
    write_case(str(cases / "old artery form"), mesh_case(arteries=[{"file": "lca.stl", "roots": [[1, 2, 3]]}]))
    write_case(str(cases / "not utf8"), text="")
    (cases / "not utf8" / "case.json").write_bytes(b'{"arteries": "\xff\xfe"}')
    phantom_case(str(cases / "unknown option"), "seed1", options={"sensitivity": True})
    phantom_case(str(cases / "both thresholds"), "seed1", options={"theta_max": 60, "theta_max_percentile": 95})
    truth = truth_of("seed1")
    spec = phantom_case(str(cases / "obstruction without lv"), "seed1", [truth["arteries"][0]["root_click"]])
    del spec["lv"]
    write_case(str(cases / "obstruction without lv"), spec)
    phantom_case(str(cases / "user result folder"), "seed1")
    write_case(str(cases / "bad\nname"), mesh_case())  # a control character: skipped, with a warning
    # A RESULTS_DIR already holding a user's files, one in the result folder of a case.
    (results / "cases" / "user result folder" / "result").mkdir(parents=True)
    (results / "cases" / "user result folder" / "result" / "mine.txt").write_text("mine")
    (results / "notes.txt").write_text("notes")
    (results / "mine").mkdir()
    (results / "mine" / "keep.stl").write_text("solid")
    return cases, results, snakemake(cases, results)


def test_each_hostile_case_is_one_row_with_its_error(hostile):
    cases, results, ran = hostile
    assert ran.returncode == 0, ran.stderr
    table = read_table(results / "cohort.tsv")
    assert sorted(table) == sorted(EXPECTED)
    for name, start in EXPECTED.items():
        assert table[name]["error"].startswith(start), (name, table[name]["error"])
        assert table[name]["at_risk_ml"] == ""
    assert "skipped" in ran.stderr and "bad\\nname" in ran.stderr
    assert "already" in table["user result folder"]["error"] or "--force" in table["user result folder"]["error"]


def test_a_users_files_in_the_results_folder_stay(hostile):
    _, results, _ = hostile
    assert (results / "notes.txt").read_text() == "notes"
    assert (results / "mine" / "keep.stl").read_text() == "solid"
    assert (results / "cases" / "user result folder" / "result" / "mine.txt").read_text() == "mine"
    assert sorted(os.listdir(results / "cases" / "user result folder" / "result")) == ["mine.txt"]


def test_results_inside_the_cases_or_no_config_is_refused(hostile, tmp_path):
    cases, _, _ = hostile
    inside = snakemake(cases, cases / "results")
    assert inside.returncode != 0 and "must be apart" in inside.stderr + inside.stdout
    assert not (cases / "results").exists()
    bare = snakemake(tmp_path / "nowhere", tmp_path / "results")
    assert bare.returncode != 0 and "is not a folder" in bare.stderr + bare.stdout


def test_a_labelmap_case_becomes_the_labelmap_options(tmp_path):
    (tmp_path / "seg.nii.gz").write_bytes(b"")
    case = {"labelmap": "seg.nii.gz", "arteries": [{"label": "1"}, {"label": 2, "roots": [[1, 2, 3.5]]}],
            "lv_label": "3", "aorta_label": 4, "obstructions": [[4, 5, 6]],
            "options": {"delta_min": 1.5, "no_prune": True, "no_territory": [0, 3]}}
    casefile.validate(case)
    assert casefile.run_arguments(str(tmp_path), case) == [
        "run", "--labelmap", str(tmp_path / "seg.nii.gz"), "--artery-label", "1",
        "--artery-label", "2", "--root", "1.0,2.0,3.5", "--lv-label", "3", "--aorta-label", "4",
        "--delta-min", "1.5", "--no-territory", "0", "--no-territory", "3", "--no-prune"]
    del case["aorta_label"]  # then every artery needs its roots
    with pytest.raises(casefile.CaseError, match="arteries/0: 'roots' is a required property"):
        casefile.validate(case)
    assert casefile.estimate_mem_mb([]) == 256


def test_the_slurm_profile_plans_one_core_per_case_and_memory_from_the_input_size(hostile, tmp_path):
    """Slurm is not installed here: a dry run through the profile is what can be checked."""
    cases, _, _ = hostile
    dry = snakemake(cases, tmp_path / "results", "-n", "--profile", os.path.join(WORKFLOW, "profiles", "slurm"))
    assert dry.returncode == 0, dry.stderr + dry.stdout
    jobs = [block for block in (dry.stdout + dry.stderr).split("\n\n") if "rule run:" in block]
    assert len(jobs) == len(EXPECTED)
    (job,) = [j for j in jobs if "wildcards: case=user result folder" in j]
    files = casefile.input_files(str(cases / "user result folder"))
    assert len(files) == 3 and casefile.estimate_mem_mb(files) > 256
    resources = dict(item.split("=", 1) for item in job.split("resources: ")[1].splitlines()[0].split(", "))
    assert int(resources["mem_mb"]) == casefile.estimate_mem_mb(files)
    assert resources["cpus_per_task"] == "1" and int(resources["runtime"]) >= 10
    assert "localrule validate:" in dry.stdout + dry.stderr and "localrule collect:" in dry.stdout + dry.stderr


def test_the_report_step_runs_where_medialabc_has_a_report_command(tmp_path):
    """`medialabc report` is not in every build: a medialabc on PATH that has one (here a wrapper of the
    real one whose report writes its arguments) gets it called, with the case's obstructions."""
    import shutil
    import stat
    real = shutil.which("medialabc")
    fake_bin = tmp_path / "bin"
    fake_bin.mkdir()
    wrapper = fake_bin / "medialabc"
    wrapper.write_text('#!/bin/sh\nif [ "$1" = report ]; then\n  [ "$2" = --help ] && exit 0\n'
                       '  for a; do last=$a; done; mkdir -p "$last" && printf "%%s\\n" "$@" > "$last/args.txt"; exit 0\n'
                       'fi\nexec "%s" "$@"\n' % real)
    wrapper.chmod(wrapper.stat().st_mode | stat.S_IXUSR)
    cases, results = tmp_path / "cases", tmp_path / "results"
    truth = truth_of("seed1")
    point = truth["arteries"][0]["branches"][1]["points"][5]
    phantom_case(str(cases / "seed1"), "seed1", [point])
    env = dict(os.environ, PATH=str(fake_bin) + os.pathsep + os.environ["PATH"])
    import subprocess
    ran = subprocess.run(["snakemake", "--snakefile", os.path.join(WORKFLOW, "Snakefile"), "--cores", "1",
                          "--config", "cases=%s" % cases, "results=%s" % results],
                         capture_output=True, text=True, timeout=600, env=env)
    assert ran.returncode == 0, ran.stderr
    row = read_table(results / "cohort.tsv")["seed1"]
    report = os.path.realpath(results / "cases" / "seed1" / "report")
    assert row["error"] == "" and row["report"] == report
    with open(os.path.join(report, "args.txt")) as f:
        args = f.read().split()
    assert args == ["report", "--result", os.path.realpath(results / "cases" / "seed1" / "result"),
                    "--obstruction", casefile.point_arg(point), "--out", report]
