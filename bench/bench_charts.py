#!/usr/bin/python3
"""Charts of `envlight bench` from DIR/results.csv and DIR/fronts.csv; draws only.

Writes DIR/sh.png (irradiance error vs bake ms and vs coefficient count, per map),
DIR/occlusion_<scene>.png (AO error vs ms per frame: disk tree variants and Embree, the
disk-cpu front and its knee, the defaults, and Embree's front at 1/5 of its ms) and
DIR/scaling.png (ms per frame vs vertices, log-log). `envlight bench` runs it at the end.

The fronts, knees, defaults and speed-ups are computed once, by `envlight bench`
(bench/sweep/fronts_file.h says what fronts.csv holds), and only drawn here.

Usage: /usr/bin/python3 bench/bench_charts.py DIR
(Debian: apt-get install python3-matplotlib)
"""
import csv
import math
import os
import sys

MARKERS = {"disk-cpu": "o", "disk-gpu": "s", "disk-brute": "D", "embree": "^", "sh": "o"}
YARDSTICK = "error_ref1024"  # occlusion: every method against the same 1024-ray reference


def num(v):
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def param(row, key):
    for item in row["params"].split(";"):
        k, _, v = item.partition("=")
        if k == key:
            return v
    return ""


def fronts_of(fronts, group, scene, what):
    """The fronts.csv records of one group, scene and kind, in front order."""
    return [f for f in fronts if f["group"] == group and f["scene"] == scene and f["what"] == what]


def one(fronts, group, scene, what):
    found = fronts_of(fronts, group, scene, what)
    return found[0] if found else None


def point(f):
    return (num(f["x"]), num(f["error"]))


def save(plt, fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def sh_chart(plt, rows, fronts, out):
    rows = [r for r in rows if r["group"] == "sh" and num(r["error"]) is not None]
    if not rows:
        return
    maps = sorted({r["scene"] for r in rows})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for i, name in enumerate(maps):
        c = colours[i % len(colours)]
        sel = [r for r in rows if r["scene"] == name]
        for ax, xkey, what in ((axes[0], "ms", "front"), (axes[1], "coeffs", "front_coeffs")):
            pts = [(num(r[xkey]), max(100 * num(r["error"]), 1e-4)) for r in sel]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=6, color=c, alpha=0.35)
            f = [(x, max(100 * e, 1e-4)) for x, e in map(point, fronts_of(fronts, "sh", name, what))]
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
    save(plt, fig, os.path.join(out, "sh.png"))


def occlusion_charts(plt, rows, fronts, out):
    xy = lambda r: (num(r["ms"]), num(r[YARDSTICK]))  # noqa: E731
    for scene in sorted({r["scene"] for r in rows if r["group"] == "occlusion"}):
        sel = [r for r in rows if r["group"] == "occlusion" and r["scene"] == scene and None not in xy(r)]
        fig, ax = plt.subplots(figsize=(7.5, 5))
        # disk-cpu one series per kernel: the kernel is the axis the sweep compares.
        series = lambda r: r["method"] + (" " + param(r, "kernel") if r["method"] == "disk-cpu" else "")  # noqa: E731
        for name in sorted({series(r) for r in sel}):
            m = [r for r in sel if series(r) == name]
            method = m[0]["method"]
            ax.scatter([xy(r)[0] for r in m], [xy(r)[1] for r in m], marker=MARKERS.get(method, "x"), s=22, alpha=0.7,
                       label=name)
            if method == "embree":
                for r in m:
                    ax.annotate(r["params"].replace("rays=", ""), xy(r), fontsize=6)
        cpu = [point(f) for f in fronts_of(fronts, "occlusion", scene, "cpu_front")]
        emb = [point(f) for f in fronts_of(fronts, "occlusion", scene, "embree_front")]
        ax.plot([p[0] for p in cpu], [p[1] for p in cpu], "-", color="tab:blue", lw=1.2, label="disk-cpu front")
        ax.plot([p[0] for p in emb], [p[1] for p in emb], "--", color="tab:red", lw=1.2, label="Embree front")
        # Where the tree would have to be for the 5x target: Embree's front at 1/5 of its ms.
        ax.plot([p[0] / 5 for p in emb], [p[1] for p in emb], ":", color="tab:red", lw=1.0,
                label="Embree front, ms / 5 (5x target)")
        knee = one(fronts, "occlusion", scene, "knee")
        if knee:
            ax.scatter(*point(knee), marker="*", s=160, facecolors="none", edgecolors="black", lw=1.2,
                       label="knee: " + knee["params"].replace(";", " "), zorder=5)
        default = one(fronts, "occlusion", scene, "defaults")
        if default and None not in point(default):
            ax.scatter(*point(default), marker="o", s=120, facecolors="none", edgecolors="tab:green", lw=1.5,
                       label="defaults", zorder=5)
        best = one(fronts, "occlusion", scene, "best_tree")
        b = num(best["speedup"]) if best else None
        verdict = ("no tree configuration as accurate as any Embree" if b is None else
                   f"best tree vs Embree at equal or lower error: {b:.2f}x " + ("(>= 5x)" if b >= 5 else "(not 5x)"))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ms per frame")
        ax.set_ylabel("AO mean abs error vs Embree 1024 rays")
        ax.set_title(f"occlusion: {scene} ({sel[0]['vertices'] if sel else '?'} vertices)\n{verdict}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
        save(plt, fig, os.path.join(out, f"occlusion_{scene}.png"))


def scaling_chart(plt, rows, out):
    rows = [r for r in rows if r["group"] == "scaling" and num(r["ms"]) is not None]
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for method in sorted({r["method"] for r in rows}):
        m = sorted((int(r["vertices"]), num(r["ms"])) for r in rows if r["method"] == method)
        ax.plot([p[0] for p in m], [p[1] for p in m], "-" + MARKERS.get(method, "x"), label=method)
    params = next((r["params"] for r in rows if r["method"] == "disk-cpu"), "")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("vertices")
    ax.set_ylabel("ms per frame")
    ax.set_title(f"scaling: tori, {params.replace(';', ' ')}; Embree 64 rays/vertex", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(plt, fig, os.path.join(out, "scaling.png"))


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(argv):
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 1
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = argv[0]
    rows = read_rows(os.path.join(out, "results.csv"))
    fronts = read_rows(os.path.join(out, "fronts.csv"))
    sh_chart(plt, rows, fronts, out)
    occlusion_charts(plt, rows, fronts, out)
    scaling_chart(plt, rows, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
