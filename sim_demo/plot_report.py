# Plots for sim_demo's reports, run by sim_demo as `python3 - MODE JSON OUTDIR` with this text
# on stdin (embedded at build time). MODE is "bench" (bench.json) or "run" (summary.json with
# its frames.csv beside it). Writes PNG files into OUTDIR and prints their names, one a line.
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


def main():
    mode, path, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(path) as f:
        data = json.load(f)
    names = bench(data, outdir) if mode == "bench" else run(data, outdir)
    for n in names:
        print(n)


main()
