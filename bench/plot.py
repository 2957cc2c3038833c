#!/usr/bin/python3
"""Draws bench/results/time_error.png and bench/results/cost_curve.png from the CSV files."""
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
MARKERS = {"fast": "o", "brute": "s", "bench": "^"}
COLOURS = {"fast": "tab:blue", "brute": "tab:red", "bench": "tab:green"}


def pareto(points):
    """The points no other point beats in both time and error."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def time_error():
    rows = list(csv.DictReader(open(os.path.join(RESULTS, "tradeoff.csv"))))
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    cols = 3
    fig, axes = plt.subplots(math.ceil(len(scenes) / cols), cols, figsize=(16, 4.6 * math.ceil(len(scenes) / cols)),
                             squeeze=False)
    for ax, scene in zip(axes.flat, scenes):
        mine = [r for r in rows if r["scene"] == scene]
        points = []
        for r in mine:
            t, e = float(r["seconds"]), max(float(r["rmse"]), 1e-2)
            points.append((t, e, r["config"]))
            ax.scatter(t, e, marker=MARKERS[r["path"]], color=COLOURS[r["path"]], s=36, zorder=3)
        front = pareto(points)
        # Labels for the front and for the two paths the table compares; the
        # rest are told apart by marker and listed in tradeoff.csv.
        for t, e, name in points:
            if (t, e, name) in front or name in ("brute force", "fast 1 spp"):
                ax.annotate(name.replace("bench ", "").replace("fast ", ""), (t, e), fontsize=7,
                            xytext=(4, 4), textcoords="offset points")
        ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="black", lw=1.2, zorder=2,
                label="Pareto front")
        ax.scatter([p[0] for p in front], [p[1] for p in front], facecolors="none", edgecolors="black", s=110, zorder=4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(scene)
        ax.set_xlabel("render time (s)")
        ax.set_ylabel("RMSE against 1024 spp (8-bit levels)")
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(scenes):]:
        ax.axis("off")
    handles = [plt.Line2D([], [], marker=MARKERS[k], color=COLOURS[k], ls="", label=label)
               for k, label in [("fast", "fast path (2 threads)"), ("brute", "brute force (1 thread)"),
                                ("bench", "float/double x naive/robust (bench tracer, 1 thread)")]]
    handles.append(plt.Line2D([], [], color="black", label="Pareto front (circled)"))
    fig.legend(handles=handles, loc="upper center", ncol=4)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(os.path.join(RESULTS, "time_error.png"), dpi=110)


def cost_curve():
    rows = list(csv.DictReader(open(os.path.join(RESULTS, "cost_curve.csv"))))
    fig, (ax, mem) = plt.subplots(1, 2, figsize=(13, 5))
    n = [int(r["count"]) for r in rows]
    for key, label, style in [("ours_s", "ours, whole process (2 threads)", "o-"),
                              ("brute_s", "brute force, whole process (1 thread)", "s-"),
                              ("pov_trace_s", "POV-Ray 3.7 trace time (2 threads)", "^-")]:
        pts = [(int(r["count"]), float(r[key])) for r in rows if r.get(key)]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
    size = "%sx%s" % (rows[0]["width"], rows[0]["height"])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("objects N (random spheres and boxes)")
    ax.set_ylabel("seconds")
    ax.set_title("cost of N objects at " + size)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    for key, label, style in [("ours_mb", "ours", "o-"), ("pov_mb", "POV-Ray 3.7", "^-")]:
        pts = [(int(r["count"]), float(r[key])) for r in rows if r.get(key)]
        if pts:
            mem.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
    mem.set_xscale("log")
    mem.set_yscale("log")
    mem.set_xlabel("objects N")
    mem.set_ylabel("peak resident memory (MB)")
    mem.set_title("peak memory of the same runs")
    mem.grid(True, which="both", alpha=0.3)
    mem.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "cost_curve.png"), dpi=110)


if __name__ == "__main__":
    if os.path.exists(os.path.join(RESULTS, "tradeoff.csv")):
        time_error()
    if os.path.exists(os.path.join(RESULTS, "cost_curve.csv")):
        cost_curve()
