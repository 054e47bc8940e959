# SPDX-License-Identifier: AGPL-3.0-or-later
"""Case folders for the workflow tests, made from the phantoms the `phantoms` fixture writes, and the
workflow's command.

CTest sets MEDIALABC_PHANTOM_DIR (the phantoms), MEDIALABC_WORKFLOW_DIR (workflow/) and PATH (the build
tree's medialabc first).
"""
import json
import os
import shutil
import subprocess

PHANTOMS = os.environ.get("MEDIALABC_PHANTOM_DIR", "phantoms")
WORKFLOW = os.environ.get("MEDIALABC_WORKFLOW_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "workflow"))
SNAKEFILE = os.path.join(WORKFLOW, "Snakefile")


def truth_of(phantom):
    with open(os.path.join(PHANTOMS, phantom, "truth.json")) as f:
        return json.load(f)


def branch_point(truth, name, at=0.3):
    """A point on branch `name` (LAD, RCA, ...) at `at` of its length: an obstruction."""
    points = next(b for a in truth["arteries"] for b in a["branches"] if b["name"] == name)["points"]
    return points[int(len(points) * at)]


def write_case(folder, spec=None, text=None):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "case.json"), "w") as f:
        f.write(text if text is not None else json.dumps(spec))


def phantom_case(folder, phantom, obstructions=(), options=None, copy=False):
    """A case in the mesh form over phantom `phantom`'s meshes (copied, or linked), rooted at its clicks."""
    truth = truth_of(phantom)
    os.makedirs(folder, exist_ok=True)
    for name in [a["file"] for a in truth["arteries"]] + [truth["lv"]["file"]]:
        source = os.path.join(PHANTOMS, phantom, name)
        (shutil.copyfile if copy else os.symlink)(os.path.abspath(source), os.path.join(folder, name))
    spec = {"arteries": [{"mesh": a["file"], "roots": [a["root_click"]]} for a in truth["arteries"]],
            "lv": truth["lv"]["file"], "obstructions": [list(p) for p in obstructions]}
    if options:
        spec["options"] = options
    write_case(folder, spec)
    return spec


def snakemake(cases, results, *extra, timeout=900):
    return subprocess.run(["snakemake", "--snakefile", SNAKEFILE, "--cores", "2", *extra,
                           "--config", "cases=" + str(cases), "results=" + str(results)],
                          capture_output=True, text=True, timeout=timeout)


def jobs_planned(cases, results):
    """{rule: job count} that a dry run plans ({} when there is nothing to be done)."""
    dry = snakemake(cases, results, "-n")
    assert dry.returncode == 0, dry.stderr + dry.stdout
    text = dry.stdout + dry.stderr
    if "Nothing to be done" in text:
        return {}
    counts, table = {}, False
    for line in text.splitlines():
        words = line.split()
        if words[:2] == ["job", "count"]:
            table = True
        elif table and len(words) >= 2 and words[1].isdigit() and words[0] not in ("total", "job"):
            counts[words[0]] = int(words[1])
        elif table and words and words[0] == "total":
            break
    assert counts, text
    return counts


def read_table(path):
    import csv
    with open(path, newline="") as f:
        return {r["case"]: r for r in csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE)}
