#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Centerline accuracy of labelmap input against the windowed-sinc smoothing count.

Writes each phantom as a labelmap (`medialabc-phantom --labelmap seg.nrrd`, cached in WORK), makes the
LCA and RCA surfaces with `medialabc mesh --smoothing K` for every K, runs `medialabc run` on them from
the truth's roots and scores the centerlines as `scripts/bifurcation_accuracy.py` does (mean and p95
distance over the true radius, branches found, spurious ends). One line per phantom and K.

    /usr/bin/python3 scripts/labelmap_smoothing.py --build build [--work DIR] [--smoothing 10,20]

The phantoms: the four grids of the test suite's labelmap cases (classic seeds 1, 2, 4 and varied seed 3)
and three more made only to check the default (varied 5, classic 3, varied 7 on other grids).
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bifurcation_accuracy as ba  # noqa: E402

PHANTOMS = {
    "seed1": "--seed 1 --voxel 0.4 --oblique 25",
    "seed2": "--seed 2 --voxel 0.35,0.45,0.5 --oblique -20",
    "seed4": "--seed 4 --voxel 0.5,0.4,0.3 --oblique 28",
    "varied3": "--seed 3 --anatomy varied --voxel 0.3,0.3,0.45 --oblique 22",
    "varied5": "--seed 5 --anatomy varied --voxel 0.4,0.35,0.5 --oblique -15",
    "classic3": "--seed 3 --voxel 0.45 --oblique 30",
    "varied7": "--seed 7 --anatomy varied --voxel 0.3,0.4,0.35 --oblique 12",
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--work", default=None, help="phantoms, meshes and results (default BUILD/labelmap-smoothing)")
    ap.add_argument("--smoothing", default="10,20", help="comma-separated iteration counts")
    args = ap.parse_args()
    work = args.work or os.path.join(args.build, "labelmap-smoothing")
    binary = os.path.join(args.build, "bin")
    counts = [int(k) for k in args.smoothing.split(",")]
    for name, flags in PHANTOMS.items():
        phantom = os.path.join(work, name)
        if not os.path.exists(os.path.join(phantom, "seg.nrrd")):
            subprocess.run([os.path.join(binary, "medialabc-phantom")] + flags.split() +
                           ["--labelmap", "seg.nrrd", "--out", phantom], check=True, capture_output=True)
        truth = json.load(open(os.path.join(phantom, "truth.json")))
        for k in counts:
            command = [os.path.join(binary, "medialabc"), "run", "--force", "--quiet",
                       "--out", os.path.join(work, "%s-result-%d" % (name, k))]
            for label, artery in enumerate(truth["arteries"], start=1):
                mesh = os.path.join(work, "%s-%s-%d.stl" % (name, artery["name"].lower(), k))
                subprocess.run([os.path.join(binary, "medialabc"), "mesh", "--labelmap", os.path.join(phantom, "seg.nrrd"),
                                "--label", str(label), "--out", mesh, "--smoothing", str(k), "--force"],
                               check=True, capture_output=True)
                command += ["--artery", mesh, "--root", ",".join(map(repr, artery["root_click"]))]
            subprocess.run(command, check=True, capture_output=True)
            lines = ba.centerlines(command[command.index("--out") + 1])
            scores = []
            for i, artery in enumerate(truth["arteries"]):
                branches, mean, p95 = ba.score(artery, lines[i])
                _, _, spurious = ba.ends(artery, lines[i])
                missing = sum(1 for b in branches if b[6] < 0.9)
                scores.append("%s mean %.3f p95 %.3f not found %d spurious %d" % (artery["name"], mean, p95, missing, spurious))
            print("%-8s smoothing %3d  %s" % (name, k, " | ".join(scores)), flush=True)


if __name__ == "__main__":
    main()
