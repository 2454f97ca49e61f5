#!/usr/bin/python3
"""Charts of `envlight bench` from DIR/results.csv, Pareto fronts drawn as lines.

Writes DIR/sh.png (irradiance error vs bake ms and vs coefficient count, per map),
DIR/occlusion_<scene>.png (AO error vs ms per frame: disk tree variants and Embree) and
DIR/scaling.png (ms per frame vs vertices, log-log). `envlight bench` runs it at the end.

Usage: /usr/bin/python3 bench/bench_charts.py DIR   (Debian: apt-get install python3-matplotlib)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {"disk-cpu": "o", "disk-gpu": "s", "disk-brute": "D", "embree": "^", "sh": "o"}


def num(v):
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except ValueError:
        return None


def pareto(points):
    """points: (x, y, ...) lower is better in both; returns the front sorted by x."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def sh_chart(rows, out):
    rows = [r for r in rows if r["group"] == "sh" and num(r["error"]) is not None]
    if not rows:
        return
    maps = sorted({r["scene"] for r in rows})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for i, name in enumerate(maps):
        c = colours[i % len(colours)]
        sel = [r for r in rows if r["scene"] == name]
        for ax, xkey in ((axes[0], "ms"), (axes[1], "coeffs")):
            pts = [(num(r[xkey]), max(100 * num(r["error"]), 1e-4)) for r in sel]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=6, color=c, alpha=0.35)
            f = pareto(pts)
            ax.plot([p[0] for p in f], [p[1] for p in f], "-", color=c, lw=1.5, label=name + " front")
    for ax, xl in ((axes[0], "bake ms (extraction + projection + window)"), (axes[1], "SH coefficients (L+1)^2")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.axhline(1.0, color="black", lw=0.8)
        ax.set_xlabel(xl)
        ax.set_ylabel("mean relative irradiance error (%)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("SH: order 1-8 x window x extraction; lines = Pareto fronts; 1 % target")
    save(fig, os.path.join(out, "sh.png"))


def occlusion_charts(rows, out):
    rows = [r for r in rows if r["group"] == "occlusion" and num(r["error_ref1024"]) is not None]
    for scene in sorted({r["scene"] for r in rows}):
        sel = [r for r in rows if r["scene"] == scene]
        fig, ax = plt.subplots(figsize=(7, 4.8))
        for method in sorted({r["method"] for r in sel}):
            m = [r for r in sel if r["method"] == method]
            ax.scatter([num(r["ms"]) for r in m], [num(r["error_ref1024"]) for r in m], marker=MARKERS.get(method, "x"),
                       s=22, alpha=0.7, label=method)
            if method == "embree":
                for r in m:
                    ax.annotate(r["params"].replace("rays=", ""), (num(r["ms"]), num(r["error_ref1024"])), fontsize=6)
        disk = pareto([(num(r["ms"]), num(r["error_ref1024"])) for r in sel if r["method"].startswith("disk")])
        emb = pareto([(num(r["ms"]), num(r["error_ref1024"])) for r in sel if r["method"] == "embree"])
        ax.plot([p[0] for p in disk], [p[1] for p in disk], "-", color="tab:blue", lw=1.2, label="disk-tree front")
        ax.plot([p[0] for p in emb], [p[1] for p in emb], "--", color="tab:red", lw=1.2, label="Embree front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ms per frame")
        ax.set_ylabel("AO mean abs error vs Embree 1024 rays")
        ax.set_title(f"occlusion: {scene} ({sel[0]['vertices']} vertices)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, os.path.join(out, f"occlusion_{scene}.png"))


def scaling_chart(rows, out):
    rows = [r for r in rows if r["group"] == "scaling" and num(r["ms"]) is not None]
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for method in sorted({r["method"] for r in rows}):
        m = sorted((int(r["vertices"]), num(r["ms"])) for r in rows if r["method"] == method)
        ax.plot([p[0] for p in m], [p[1] for p in m], "-" + MARKERS.get(method, "x"), label=method)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("vertices")
    ax.set_ylabel("ms per frame")
    ax.set_title("scaling: tori, lod 0.25, 16 dirs; Embree 64 rays/vertex")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, os.path.join(out, "scaling.png"))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 1
    out = sys.argv[1]
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    sh_chart(rows, out)
    occlusion_charts(rows, out)
    scaling_chart(rows, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
