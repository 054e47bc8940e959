# SPDX-License-Identifier: AGPL-3.0-or-later
"""The cohort plot: myocardium at risk (fraction of the LV) and run time per case; failed cases marked.

    python3 plot.py COHORT.tsv COHORT.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    return float(text) if text else None


def main(table, png):
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    names = [r["case"] for r in rows]
    fractions = [number(r["at_risk_fraction"]) for r in rows]
    seconds = [number(r["run_seconds"]) for r in rows]
    failed = [bool(r["error"]) for r in rows]
    x = range(len(rows))
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(max(6, 0.5 * len(rows) + 2), 6))
    top.bar(x, [100 * v if v is not None else 0 for v in fractions], color="#c0392b")
    top.set_ylabel("myocardium at risk (% of LV)")
    top.set_ylim(0, 100)
    bottom.bar(x, [v or 0 for v in seconds], color="#2c7fb8")
    bottom.set_ylabel("medialabc run (s)")
    for i, bad in enumerate(failed):
        if bad:
            top.text(i, 2, "error", rotation=90, ha="center", va="bottom", color="black", fontsize=8)
        elif fractions[i] is None:
            top.text(i, 2, "no obstruction", rotation=90, ha="center", va="bottom", color="gray", fontsize=8)
    bottom.set_xticks(list(x))
    bottom.set_xticklabels(names, rotation=60, ha="right", fontsize=8)
    top.set_title("Cohort: %d cases, %d with an error" % (len(rows), sum(failed)))
    fig.tight_layout()
    fig.savefig(png, dpi=100)


if __name__ == "__main__":
    main(*sys.argv[1:3])
