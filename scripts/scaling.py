# SPDX-License-Identifier: AGPL-3.0-or-later
"""How `medialabc run` grows with mesh size, next to CGAL's mean curvature flow skeleton.

Makes phantoms at multiples of the Model-13 size (12,000 faces per artery, 70,000 LV faces), runs
`medialabc run` on each (LCA + RCA + LV, roots from truth.json) under /usr/bin/time for the peak RSS,
then on each artery alone, times `medialabc-mcf-skeleton` on each LCA, and writes into BUILD/scaling/:
  scaling.tsv    one row per size: per-stage ms, total and RSS of the whole run, MCF. The artery stages
                 (summed over both arteries) are timed in runs of one artery each: in the whole run the
                 LV shares the cores, the memory bus and the caches with them, and two arteries in one
                 run take turns at TetGen (one CDT at a time), so that their times there measure the
                 others' work as much as their own. `lca_axis_ms` is the LCA's run alone, a process
                 like `medialabc-mcf-skeleton`'s;
                 lv_refined 1 where the phantom's LV was too coarse and was refined (see lv_mesh)
  exponents.tsv  least-squares slope of log(ms) against log(faces) per stage: time ~ faces^exponent
  scaling.png    the log-log curves

usage: /usr/bin/python3 scripts/scaling.py [--build build] [--factors 1,2,4,8] [--repeats 3]
Needs the targets medialabc, medialabc-phantom and medialabc-mcf-skeleton built in BUILD.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

ARTERY_FACES = 12000  # per artery mesh, Model-13 size
LV_FACES = 70000
ARTERY_STAGES = ["check", "cdt", "graph", "forward", "backward", "outrageous", "shave", "straighten",
                 "prune", "recenter", "junction", "segment-axis", "segment-artery"]
AXIS_STAGES = ARTERY_STAGES[:ARTERY_STAGES.index("segment-axis") + 1]  # what MCF skeletonization replaces
LV_STAGES = {"lv-check": "check", "tets-lv": "tets-lv", "segment-lv": "segment-lv"}  # column -> summary key


def tool(build, name):
    path = build / "bin" / name
    if not path.exists():
        sys.exit(f"scaling.py: {path} is missing; build it: cmake --build {build} --target {name}")
    return str(path)


def make_phantom(build, artery_faces, lv_faces):
    """The phantom of that size in BUILD/scaling/, generated unless already there."""
    out = build / "scaling" / f"phantom-a{artery_faces}-l{lv_faces}"
    if not (out / "truth.json").exists():
        print(f"  phantom {artery_faces} artery / {lv_faces} LV faces ...", flush=True)
        subprocess.run([tool(build, "medialabc-phantom"), "--seed", "1", "--out", str(out),
                        "--artery-faces", str(artery_faces), "--lv-faces", str(lv_faces)],
                       check=True, stdout=subprocess.DEVNULL)
    return out


def lv_mesh(phantom, lv_faces):
    """The phantom's lv.stl, or lv-refined.stl with about `lv_faces` faces where lv.stl falls short.

    medialabc-phantom meshes the LV on a fixed 0.4 mm grid and only decimates, so it tops out near
    270k faces. Splitting every triangle in four keeps the surface exactly; VTK's quadric decimation
    then brings the count down to the target (the result still passes `medialabc check`)."""
    import math
    import vtk

    refined = phantom / "lv-refined.stl"
    if refined.exists():
        return refined
    reader = vtk.vtkSTLReader()
    reader.SetFileName(str(phantom / "lv.stl"))
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    faces = clean.GetOutput().GetNumberOfCells()
    if faces >= 0.9 * lv_faces:
        return phantom / "lv.stl"
    print(f"  LV has {faces} faces: subdividing and decimating to {lv_faces} ...", flush=True)
    split = vtk.vtkLinearSubdivisionFilter()
    split.SetInputConnection(clean.GetOutputPort())
    split.SetNumberOfSubdivisions(math.ceil(math.log(lv_faces / faces, 4)))
    split.Update()
    decimate = vtk.vtkQuadricDecimation()
    decimate.SetInputConnection(split.GetOutputPort())
    decimate.SetTargetReduction(1.0 - lv_faces / split.GetOutput().GetNumberOfCells())
    decimate.VolumePreservationOn()
    writer = vtk.vtkSTLWriter()
    writer.SetFileName(str(refined))
    writer.SetFileTypeToBinary()
    writer.SetInputConnection(decimate.GetOutputPort())
    writer.Write()
    return refined


def run_pipeline(build, phantom, lv, out, only=None):
    """Runs medialabc on the phantom's arteries (`only`: the one of that name) and `lv` (None: no LV);
    returns summary.json and the peak RSS in MB."""
    truth = json.loads((phantom / "truth.json").read_text())
    command = ["/usr/bin/time", "-f", "%M", "-o", str(out) + ".rss", tool(build, "medialabc"), "run"]
    for artery in truth["arteries"]:
        if only is not None and artery["name"] != only:
            continue
        command += ["--artery", str(phantom / artery["file"]),
                    "--root", ",".join(repr(c) for c in artery["root_click"])]
    command += (["--lv", str(lv)] if lv else []) + ["--out", str(out)]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    peak_kb = int(Path(str(out) + ".rss").read_text().split()[-1])
    return json.loads((out / "summary.json").read_text()), peak_kb / 1024.0


def mcf_ms(build, mesh):
    result = subprocess.run([tool(build, "medialabc-mcf-skeleton"), str(mesh)], check=True,
                            capture_output=True, text=True)
    return float(result.stdout.split()[0])


def measure(build, factor):
    """One row of scaling.tsv: the fastest of the repeats per stage, the largest RSS."""
    artery_faces, lv_faces = ARTERY_FACES * factor, LV_FACES * factor
    phantom = make_phantom(build, artery_faces, lv_faces)
    lv = lv_mesh(phantom, lv_faces)
    summary, rss = run_pipeline(build, phantom, lv, build / "scaling" / f"run-{factor}x")
    truth = json.loads((phantom / "truth.json").read_text())
    arteries = [run_pipeline(build, phantom, None, build / "scaling" / f"{a['name'].lower()}-{factor}x", a["name"])[0]["arteries"][0]
                for a in truth["arteries"]]
    row = {"factor": factor, "artery_faces": artery_faces, "lv_faces": lv_faces, "lv_refined": int(lv.name != "lv.stl"),
           "artery_faces_actual": sum(a["diagnostics"]["faces"] for a in arteries),
           "lv_faces_actual": summary["lv"]["diagnostics"]["faces"]}
    for stage in ARTERY_STAGES:
        row[stage + "_ms"] = sum(a["stages"][stage]["ms"] for a in arteries)
    for column, key in LV_STAGES.items():
        row[column + "_ms"] = summary["lv"]["stages"][key]["ms"]
    row["total_ms"] = summary["total_ms"]
    row["peak_rss_mb"] = rss
    row["lca_axis_ms"] = sum(arteries[0]["stages"][s]["ms"] for s in AXIS_STAGES)
    row["mcf_ms"] = mcf_ms(build, phantom / "lca.stl")
    return row


def best_of(rows):
    """Repeats of one size merged: minimum time per column (noise only adds), maximum RSS."""
    merged = dict(rows[0])
    for key in merged:
        if key.endswith("_ms"):
            merged[key] = min(r[key] for r in rows)
    merged["peak_rss_mb"] = max(r["peak_rss_mb"] for r in rows)
    return merged


def write_tsv(path, rows, columns):
    with open(path, "w") as f:
        f.write("\t".join(columns) + "\n")
        for r in rows:
            f.write("\t".join(f"{r[c]:.3f}" if isinstance(r[c], float) else str(r[c]) for c in columns) + "\n")


def fit(x, y):
    """Slope and R^2 of log y against log x; None when a time is 0 (below the clock's resolution)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 2 or np.any(y <= 0):
        return None
    lx, ly = np.log(x), np.log(y)
    slope, intercept = np.polyfit(lx, ly, 1)
    residual = ly - (slope * lx + intercept)
    total = np.sum((ly - ly.mean()) ** 2)
    return slope, 1.0 - np.sum(residual ** 2) / total if total > 0 else 1.0


def quantities():
    """(column, versus) for every fitted quantity: artery work against artery faces, LV work against LV faces."""
    artery = [s + "_ms" for s in ARTERY_STAGES] + ["lca_axis_ms", "mcf_ms"]
    lv = [c + "_ms" for c in LV_STAGES] + ["total_ms", "peak_rss_mb"]
    return [(c, "artery_faces_actual") for c in artery] + [(c, "lv_faces_actual") for c in lv]


def exponents(rows):
    table = []
    for column, versus in quantities():
        result = fit([r[versus] for r in rows], [r[column] for r in rows])
        if result:
            table.append({"quantity": column, "versus": versus, "exponent": result[0], "r2": result[1],
                          "at_smallest": rows[0][column], "at_largest": rows[-1][column]})
    return table


# Twelve colours told apart easily; black is kept for the comparison curves, grey for the guide.
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
           "tab:olive", "tab:cyan", "navy", "darkgoldenrod", "magenta"]
MARKERS = "osD^v<>pPX*h"


def plot(rows, table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    slope = {t["quantity"]: t["exponent"] for t in table}
    fig, axes = plt.subplots(1, 3, figsize=(18, 7.5), gridspec_kw={"width_ratios": [1.3, 1, 0.8]})

    def curve(ax, x, column, label, **style):
        k = slope.get(column)
        ax.loglog(x, [r[column] for r in rows], label=f"{label}  (k={k:.2f})" if k is not None else label, **style)

    def guide(ax, x, y0):
        ax.loglog([x[0], x[-1]], [y0, y0 * x[-1] / x[0]], ":", color="grey", lw=1.5, label="slope 1 (linear)")

    def axis(ax, x, title, xlabel, ylabel):
        ax.set(title=title, xlabel=xlabel, ylabel=ylabel)
        ax.set_xticks(x)
        ax.set_xticklabels([f"{v / 1000:.0f}k" for v in x])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, frameon=False)

    ax = axes[0]
    x = [r["artery_faces_actual"] / 2 for r in rows]
    curve(ax, x, "lca_axis_ms", "LCA check..segment-axis", color="black", lw=3, marker="o", alpha=0.6)
    curve(ax, x, "mcf_ms", "LCA CGAL MCF skeleton", color="black", lw=3, ls="--", marker="s", alpha=0.6)
    for stage, colour, marker in zip(ARTERY_STAGES, COLOURS, MARKERS):
        curve(ax, x, stage + "_ms", stage, color=colour, marker=marker, lw=1.6)
    guide(ax, x, rows[0]["recenter_ms"] / 3)
    axis(ax, x, "Artery stages (LCA + RCA, run without the LV)", "faces per artery mesh", "time (ms)")

    ax = axes[1]
    x = [r["lv_faces_actual"] for r in rows]
    curve(ax, x, "total_ms", "total (medialabc run)", color="black", lw=3, marker="o", alpha=0.6)
    for column, colour, marker in zip(LV_STAGES, COLOURS, MARKERS):
        curve(ax, x, column + "_ms", column, color=colour, marker=marker, lw=2)
    guide(ax, x, rows[0]["total_ms"] / 3)
    axis(ax, x, "LV stages and the whole run", "LV mesh faces", "time (ms)")

    ax = axes[2]
    curve(ax, x, "peak_rss_mb", "peak RSS", color="tab:red", marker="o", lw=2.5)
    guide(ax, x, rows[0]["peak_rss_mb"])
    axis(ax, x, "Memory of the whole run", "LV mesh faces", "peak RSS (MB)")

    fig.suptitle(f"Medial-ABC scaling on phantoms at {rows[0]['factor']}x..{rows[-1]['factor']}x the Model-13 size "
                 "(k: fitted exponent, time ~ faces^k)", fontsize=13)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build", type=Path)
    parser.add_argument("--factors", default="1,2,4,8", help="size multiples of Model-13, comma separated")
    parser.add_argument("--repeats", default=3, type=int, help="runs per size; the fastest counts")
    args = parser.parse_args()
    factors = [int(f) for f in args.factors.split(",")]
    (args.build / "scaling").mkdir(parents=True, exist_ok=True)

    rows = []
    for factor in factors:
        print(f"size {factor}x", flush=True)
        rows.append(best_of([measure(args.build, factor) for _ in range(args.repeats)]))
    columns = list(rows[0])
    write_tsv(args.build / "scaling" / "scaling.tsv", rows, columns)
    table = exponents(rows)
    write_tsv(args.build / "scaling" / "exponents.tsv", table,
              ["quantity", "versus", "exponent", "r2", "at_smallest", "at_largest"])
    plot(rows, table, args.build / "scaling" / "scaling.png")
    for name in ("scaling.tsv", "exponents.tsv"):
        print(f"\n{args.build / 'scaling' / name}:\n" + (args.build / "scaling" / name).read_text(), end="")
    print(f"\n{args.build / 'scaling' / 'scaling.png'}")


if __name__ == "__main__":
    main()
