# Plots for sim_demo's reports, run by sim_demo as `python3 - MODE JSON OUTDIR` with this text
# on stdin (embedded at build time). MODE is "bench" (bench.json), "run" (summary.json with
# its frames.csv beside it) or "accuracy" (accuracy.json). Writes PNG files into OUTDIR and prints their names, one a line.
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def bench(data, outdir):
    names = []
    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    for case in data["cases"]:
        ys = case.get("frame_ms_series", [])
        ax.plot(range(len(ys)), ys, label=case["name"], linewidth=1)
    ax.set_xlabel("measured frame")
    ax.set_ylabel("frame time (ms, Render + glFinish)")
    ax.set_title(f"{data['suite']} suite, {data['width']}x{data['height']}, {data['renderer']}", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "frame_times.png"))
    names.append("frame_times.png")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    keys = ["p50", "p95", "p99", "max"]
    width = 0.8 / max(1, len(data["cases"]))
    for i, case in enumerate(data["cases"]):
        values = [case["frame_ms"][k] for k in keys]
        ax.bar([k + i * width for k in range(len(keys))], values, width, label=case["name"])
    ax.set_xticks([k + width * (len(data["cases"]) - 1) / 2 for k in range(len(keys))])
    ax.set_xticklabels(keys)
    ax.set_ylabel("frame time (ms)")
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "frame_percentiles.png"))
    names.append("frame_percentiles.png")
    plt.close(fig)
    return names


def run(data, outdir):
    frames, ms, segments = [], [], []
    with open(os.path.join(outdir, "frames.csv"), newline="") as f:
        for row in csv.DictReader(f):
            frames.append(float(row["sim_time_s"]))
            ms.append(float(row["frame_ms"]))
            segments.append(row["segment"])
    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    colours = {"outside": "tab:blue", "approach": "tab:orange", "inside": "tab:red"}
    for seg, colour in colours.items():
        xs = [t for t, s in zip(frames, segments) if s == seg]
        ys = [m for m, s in zip(ms, segments) if s == seg]
        if xs:
            ax.scatter(xs, ys, s=6, color=colour, label=seg)
    ax.set_xlabel("simulation time (s)")
    ax.set_ylabel("frame time (ms, Render + glFinish)")
    ax.set_title(f"{data['scene']}, {data['width']}x{data['height']}, {data['renderer']}", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "frame_times.png"))
    plt.close(fig)
    return ["frame_times.png"]


def error_of(r):
    """The plotted error: rel_rmse, or psnr_db for the cloud pass groups' rows (larger is better:
    that axis is drawn inverted, so that better is down in every panel)."""
    return r["psnr_db"] if "psnr_db" in r else r["rel_rmse"]


def accuracy_axes(ax, setting, rows, default):
    xs = [r["ms"] for r in rows]
    psnr = any("psnr_db" in r for r in rows)
    off = [r for r in rows if not r["pareto"]]
    on = sorted((r for r in rows if r["pareto"]), key=lambda r: r["ms"])
    ax.scatter([r["ms"] for r in off], [error_of(r) for r in off], s=22, color="tab:gray",
               label="dominated", zorder=2)
    ax.plot([r["ms"] for r in on], [error_of(r) for r in on], "-o", color="tab:red", markersize=5,
            linewidth=1.2, label="Pareto front", zorder=3)
    for r in rows:
        if r["default"]:
            ax.scatter([r["ms"]], [error_of(r)], s=140, facecolors="none", edgecolors="tab:blue",
                       linewidths=1.5, zorder=4)
    ax.scatter([], [], s=140, facecolors="none", edgecolors="tab:blue", label="default")
    for r in rows:
        ax.annotate(str(r["value"]), (r["ms"], error_of(r)), textcoords="offset points", xytext=(4, 4),
                    fontsize=7)
    if xs and min(xs) > 0 and max(xs) / min(xs) > 20:
        ax.set_xscale("log")
    ax.set_xlabel("ms")
    if psnr:
        ax.set_ylabel("psnr_db (against splats; axis inverted)")
        ax.invert_yaxis()
    else:
        ax.set_ylabel("rel_rmse")
    ax.set_title(setting, fontsize=9)
    ax.grid(alpha=0.3)
    ax.margins(0.12)


def accuracy(data, outdir):
    names = []
    # Groups without rows (not measured: no GL context) get no plot.
    groups = [g["setting"] for g in data["settings"] if any(r["setting"] == g["setting"] for r in data["rows"])]
    rows = {g: [r for r in data["rows"] if r["setting"] == g] for g in groups}
    defaults = {g["setting"]: g["default"] for g in data["settings"]}
    for g in groups:
        fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
        accuracy_axes(ax, g, rows[g], defaults[g])
        ax.legend(fontsize=7)
        fig.tight_layout()
        name = f"accuracy_{g}.png"
        fig.savefig(os.path.join(outdir, name))
        plt.close(fig)
        names.append(name)
    cols = 3
    nrows = (len(groups) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.4 * nrows), dpi=100, squeeze=False)
    for i, g in enumerate(groups):
        accuracy_axes(axes[i // cols][i % cols], g, rows[g], defaults[g])
    for i in range(len(groups), nrows * cols):
        axes[i // cols][i % cols].axis("off")
    axes[0][0].legend(fontsize=7)
    renderer = data["gl"]["renderer"] if data.get("gl") else "no GL"
    fig.suptitle(f"error against time (Pareto front in red, defaults circled; GPU rows: {renderer})", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "accuracy.png"))
    plt.close(fig)
    names.append("accuracy.png")
    return names


def main():
    mode, path, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(path) as f:
        data = json.load(f)
    if mode == "bench":
        names = bench(data, outdir)
    elif mode == "accuracy":
        names = accuracy(data, outdir)
    else:
        names = run(data, outdir)
    for n in names:
        print(n)


main()
