#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Centerline accuracy at bifurcations on `medialabc-phantom --anatomy varied` phantoms.

Every true branch is sampled at its centerline points and scored by the distance to our centerline
over the true radius, from 1.5 child radii past its true take-off (no wider exclusion; the parent's
points within 1.5 child radii of a take-off and the free ends' caps are left out). Prints one line
per branch (take-off angle, mean, p95, max d/r, the fraction within 0.5 r: a branch is found at
>= 0.9) and one per artery, with its end points: ours, the truth's, and ours farther than 3 mm from
every true end (spurious).

    /usr/bin/python3 scripts/bifurcation_accuracy.py --build build --seeds 1-10 [--work DIR] [--density F]
        [--classic] [--artery-faces N] [-- RUN OPTIONS]

`--density F` first remeshes each artery isotropically to F times its faces (`medialabc-remesh`, CGAL;
the LV as it is), cached beside the phantom; `--classic` scores the classic anatomy instead of the
varied one; `--artery-faces N` makes the phantoms with N faces per artery (folders seedN-facesN).

Options after `--` go to `medialabc run` (e.g. `--no-junction`).
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
import vtk
from vtk.util import numpy_support as ns


def seeds(text):
    lo, _, hi = text.partition("-")
    return range(int(lo), int(hi or lo) + 1)


def centerlines(folder):
    """Our polylines per ArteryId."""
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(folder, "centerline.vtp"))
    r.Update()
    c = r.GetOutput()
    points = ns.vtk_to_numpy(c.GetPoints().GetData())
    artery = ns.vtk_to_numpy(c.GetCellData().GetArray("ArteryId"))
    lines, ids = {}, vtk.vtkIdList()
    for i in range(c.GetNumberOfCells()):
        c.GetCellPoints(i, ids)
        lines.setdefault(int(artery[i]), []).append(points[[ids.GetId(k) for k in range(ids.GetNumberOfIds())]])
    return lines


def distance(p, lines):
    best = np.inf
    for line in lines:
        a, b = line[:-1], line[1:]
        ab = b - a
        t = np.clip(((p - a) * ab).sum(1) / np.maximum((ab * ab).sum(1), 1e-12), 0, 1)
        best = min(best, np.sqrt((((a + t[:, None] * ab) - p) ** 2).sum(1)).min())
    return best


def take_off_angle(artery, branch):
    if branch["parent"] < 0:
        return None
    parent = np.array(artery["branches"][branch["parent"]]["points"])
    child = np.array(branch["points"])
    i = branch["parent_point_index"]
    tp = parent[min(i + 1, len(parent) - 1)] - parent[max(i - 1, 0)]
    tc = child[min(6, len(child) - 1)] - child[0]
    return float(np.degrees(np.arccos(np.dot(tp, tc) / np.linalg.norm(tp) / np.linalg.norm(tc))))


def ends(artery, lines):
    """(our end points, true end points, ours farther than 3 mm from every true one)."""
    start = np.array(artery["branches"][0]["points"][0])
    points = [tuple(np.round(p, 6)) for line in lines for p in (line[0], line[-1])]
    count = {}
    for p in points:
        count[p] = count.get(p, 0) + 1
    ours = [np.array(p) for p, n in count.items() if n == 1 and np.linalg.norm(np.array(p) - start) > 3.0]
    tips = [np.array(b["points"][-1]) for b in artery["branches"]
            if not any(c["parent"] == b["id"] and c["parent_point_index"] == len(b["points"]) - 1
                       for c in artery["branches"])]
    spurious = sum(1 for p in ours if min(np.linalg.norm(p - t) for t in tips) > 3.0)
    return len(ours), len(tips), spurious


def score(artery, lines):
    out, every = [], []
    for b in artery["branches"]:
        P, R = np.array(b["points"]), np.array(b["radii"])
        arc = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
        kids = [c for c in artery["branches"] if c["parent"] == b["id"]]
        ends_in_child = any(c["parent_point_index"] == len(P) - 1 for c in kids)
        rel = []
        for k in range(len(P)):
            if b["parent"] < 0 and arc[k] < R[0] + 1:
                continue  # the ostium's cap
            if b["parent"] >= 0 and arc[k] < 1.5 * R[0]:
                continue  # 1.5 child radii past the take-off
            if not ends_in_child and arc[-1] - arc[k] < R[-1] + 1:
                continue  # the free end's cap
            if any(np.linalg.norm(P[k] - np.array(c["points"][0])) < 1.5 * c["radii"][0] for c in kids):
                continue
            rel.append(distance(P[k], lines) / R[k])
        rel = np.array(rel)
        every += list(rel)
        out.append((b["name"], take_off_angle(artery, b), R[0], rel.mean(), np.percentile(rel, 95), rel.max(),
                    (rel <= 0.5).mean()))
    every = np.array(every)
    return out, every.mean(), np.percentile(every, 95)


def main():
    argv = sys.argv[1:]
    run_options = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--seeds", type=seeds, default=seeds("1-10"))
    ap.add_argument("--work", default=None, help="phantoms and results (default BUILD/bifurcations)")
    ap.add_argument("--density", type=float, default=1.0, help="remesh the arteries to F times their faces")
    ap.add_argument("--classic", action="store_true", help="the classic anatomy's phantoms")
    ap.add_argument("--artery-faces", type=int, default=None, help="medialabc-phantom --artery-faces N")
    args = ap.parse_args(argv)
    work = args.work or os.path.join(args.build, "bifurcations")
    binary = os.path.join(args.build, "bin")
    anatomy = "classic" if args.classic else "varied"
    for seed in args.seeds:
        faces = "" if args.artery_faces is None else "-faces%d" % args.artery_faces
        phantom = os.path.join(work, ("seed%d" if not args.classic else "classic%d") % seed + faces)
        if not os.path.exists(os.path.join(phantom, "truth.json")):
            if os.path.lexists(phantom) and not (os.path.isdir(phantom) and not os.listdir(phantom)):
                sys.exit("bifurcation_accuracy: %s exists and holds no phantom: not writing into it" % phantom)
            subprocess.run([os.path.join(binary, "medialabc-phantom"), "--seed", str(seed), "--anatomy", anatomy,
                            "--out", phantom] + (["--artery-faces", str(args.artery_faces)] if faces else []),
                           check=True, capture_output=True)
        truth = json.load(open(os.path.join(phantom, "truth.json")))
        tag = "" if args.density == 1.0 else "-density%g" % args.density
        if tag:
            remeshed = phantom + tag
            os.makedirs(remeshed, exist_ok=True)
            for a in truth["arteries"]:
                if not os.path.exists(os.path.join(remeshed, a["file"])):
                    subprocess.run([os.path.join(binary, "medialabc-remesh"), os.path.join(phantom, a["file"]),
                                    os.path.join(remeshed, a["file"]), "--density", repr(args.density)],
                                   check=True, capture_output=True)
            phantom = remeshed
        result = os.path.join(work, ("result%d" if not args.classic else "classic-result%d") % seed + faces + tag)
        command = [os.path.join(binary, "medialabc"), "run", "--force", "--out", result] + run_options
        for a in truth["arteries"]:
            command += ["--artery", os.path.join(phantom, a["file"]), "--root", ",".join(map(repr, a["root_click"]))]
        subprocess.run(command, check=True, capture_output=True)
        lines = centerlines(result)
        for i, artery in enumerate(truth["arteries"]):
            branches, mean, p95 = score(artery, lines[i])
            for name, angle, r0, m, p, mx, found in branches:
                print("seed %d %s %-5s angle %5s r0 %.2f  mean %.3f p95 %.3f max %.3f found %.2f%s" % (
                    seed, artery["name"], name, "-" if angle is None else "%.0f" % angle, r0, m, p, mx, found,
                    "" if found >= 0.9 else "  NOT FOUND"))
            n, truth_n, spurious = ends(artery, lines[i])
            print("seed %d %s all: mean d/r %.3f, p95 d/r %.3f, ends %d (truth %d, spurious %d)" % (
                seed, artery["name"], mean, p95, n, truth_n, spurious))


if __name__ == "__main__":
    main()
