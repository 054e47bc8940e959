#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""At-risk and territory accuracy on `medialabc-phantom --anatomy varied` phantoms, beyond the test suite.

Runs the phantom checks of `MedialABCTerritoryTests` (obstructions 2 mm up- and downstream of every true
take-off, the LAD/LCX/RCA obstructions, territory labels against the nearest-true-centerline labels, the
query invariants) on the given seeds, in two processes, and prints per seed the cases that fail, then one
line per check:

    /usr/bin/python3 scripts/territory_accuracy.py --build build --seeds 1-150 [--work DIR] [--jobs 2]

The phantoms are made (`medialabc-phantom --seed N --anatomy varied --out WORK/seedN`) where missing; the
same folders as `scripts/bifurcation_accuracy.py --work WORK` uses, so one work folder serves both. A
lesion case passes when the upstream obstruction puts >= 90 % and the downstream one <= 10 % of the side
branch's true territory at risk; an obstruction when Dice >= 0.97 and the volume is within 3 %; labels at
>= 98 % of the LV. Exit status 0 when every check ran (failures are reported, not an error).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


SUITE_SEEDS = {1, 2, 30, 47}  # the varied seeds of TestTerritories.cxx's AllChecksPhantoms
LESION = re.compile(r"^(varied-seed\d+) (\S+): 2 mm (upstream|downstream) of its take-off, ([\d.e+-]+) % of its territory")
OBSTRUCTION = re.compile(r"^(varied-seed\d+) (\S+) at ([\d.]+) %: at risk ([\d.e+-]+) mm3 .*truth ([\d.e+-]+) mm3, Dice ([\d.e+-]+)")
LABELS = re.compile(r"^(varied-seed\d+): territory labels agree on ([\d.e+-]+) % of the LV volume")
RESULT = re.compile(r"^\[\s+(OK|FAILED)\s+\] Phantoms/Territories\.(\w+)/(varied_seed\d+)")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", required=True)
    ap.add_argument("--seeds", type=seeds, default=seeds("1-10"))
    ap.add_argument("--work", default=None, help="phantoms (default BUILD/bifurcations)")
    ap.add_argument("--jobs", type=int, default=2, help="test processes run at once")
    args = ap.parse_args(argv)
    if not args.seeds:
        ap.error("--seeds: an empty range")
    if not os.path.isfile(os.path.join(args.build, "bin", "MedialABCTerritoryTests")):
        ap.error("--build %s: no bin/MedialABCTerritoryTests (build the project first)" % args.build)
    work = os.path.abspath(args.work or os.path.join(args.build, "bifurcations"))
    binary = os.path.join(os.path.abspath(args.build), "bin")
    os.makedirs(work, exist_ok=True)
    links = tempfile.mkdtemp(prefix="medialabc-territory-accuracy-")
    try:
        for seed in args.seeds:
            phantom = os.path.join(work, "seed%d" % seed)
            if not os.path.exists(os.path.join(phantom, "truth.json")):
                if os.path.lexists(phantom) and not (os.path.isdir(phantom) and not os.listdir(phantom)):
                    print("territory_accuracy: %s exists and holds no phantom: not writing into it" % phantom,
                          file=sys.stderr)
                    return 1
                made = subprocess.run([os.path.join(binary, "medialabc-phantom"), "--seed", str(seed), "--anatomy",
                                       "varied", "--out", phantom], capture_output=True, text=True)
                if made.returncode != 0:
                    print("territory_accuracy: seed %d: %s" % (seed, (made.stderr.strip().splitlines() or ["medialabc-phantom failed"])[-1]),
                          file=sys.stderr)
                    return 1
            os.symlink(phantom, os.path.join(links, "varied-seed%d" % seed))
        # The suite's own phantoms are not under WORK: only the seeds asked for are run.
        checks = ("LesionsNextToTakeOffs", "ObstructionsMatchTruth", "LabelsAgreeWithTruth", "QueryInvariants")
        jobs = max(1, min(args.jobs, len(args.seeds)))
        parts = [args.seeds[k::jobs] for k in range(jobs)]
        running = []
        for part in parts:
            # Seeds the suite runs by default are instantiated already (a repeat would abort the binary).
            env = dict(os.environ, MEDIALABC_PHANTOM_DIR=links,
                       MEDIALABC_MORE_PHANTOMS=",".join("varied-seed%d" % s for s in part if s not in SUITE_SEEDS))
            part_filter = ":".join("Phantoms/Territories.%s/varied_seed%d" % (check, seed) for seed in part
                                   for check in checks)
            running.append(subprocess.Popen([os.path.join(binary, "MedialABCTerritoryTests"),
                                             "--gtest_filter=" + part_filter], env=env, stdout=subprocess.PIPE,
                                            stderr=subprocess.STDOUT, text=True))
        output = [p.communicate()[0] for p in running]
    finally:
        for name in os.listdir(links):
            os.unlink(os.path.join(links, name))
        os.rmdir(links)
    lesions, obstructions, labels, results = {}, {}, {}, {}
    for text in output:
        for line in text.splitlines():
            if m := LESION.match(line):
                lesions[(m.group(1), m.group(2), m.group(3))] = float(m.group(4))
            elif m := OBSTRUCTION.match(line):
                obstructions[(m.group(1), m.group(2))] = (float(m.group(4)), float(m.group(5)), float(m.group(6)))
            elif m := LABELS.match(line):
                labels[m.group(1)] = float(m.group(2))
            elif m := RESULT.match(line):
                results[(m.group(2), m.group(3))] = m.group(1)
    asked = {"varied-seed%d" % s for s in args.seeds}
    ran = {name.replace("_", "-") for _, name in results}
    if ran != asked:
        print("territory_accuracy: no results for %s" % ", ".join(sorted(asked - ran)), file=sys.stderr)
        return 1
    by_seed = lambda k: (int(k[0].rsplit("seed", 1)[1]),) + k[1:]
    bad_lesions = sorted((k for k, v in lesions.items() if (k[2] == "upstream" and v < 90) or (k[2] == "downstream" and v > 10)),
                         key=by_seed)
    bad_obstructions = sorted((k for k, (ours, truth, dice) in obstructions.items() if dice < 0.97 or abs(ours / truth - 1) > 0.03),
                              key=by_seed)
    for k in bad_lesions:
        print("%s %s: 2 mm %s of its take-off, %.1f %% at risk" % (k[0], k[1], k[2], lesions[k]))
    for k in bad_obstructions:
        ours, truth, dice = obstructions[k]
        print("%s %s obstruction: Dice %.3f, volume %+.1f %%" % (k[0], k[1], dice, 100 * (ours / truth - 1)))
    failed_invariants = sorted(name for (check, name), r in results.items() if check == "QueryInvariants" and r != "OK")
    print("lesion cases: %d of %d pass on %d phantoms" % (len(lesions) - len(bad_lesions), len(lesions), len(asked)))
    print("LAD/LCX/RCA obstructions: %d of %d pass" % (len(obstructions) - len(bad_obstructions), len(obstructions)))
    print("territory labels: lowest %.2f %% (%s), %d of %d at >= 98 %%" % (
        min(labels.values()), min(labels, key=labels.get), sum(v >= 98 for v in labels.values()), len(labels)))
    print("query invariants: %d of %d pass%s" % (len(asked) - len(failed_invariants), len(asked),
                                                 (" (failing: %s)" % ", ".join(failed_invariants)) if failed_invariants else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
