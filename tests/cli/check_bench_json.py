"""Checks that a bench.json has the keys and types of CONTRACTS.md §6."""
import json
import math
import sys

SUMMARY = ["mean", "p50", "p95", "p99", "max"]
# CONTRACTS.md §7: the counters of the cloud passes, per case in bench.json.
COUNTERS = ["impostors_drawn", "splat_clouds", "split_clouds", "impostors_regenerated",
            "particles_splatted", "texture_bytes", "sorts", "reshades", "cloud_pass_ms",
            "shading_ms"]


def fail(message):
    print(f"check_bench_json: {message}")
    sys.exit(1)


def check_summary(where, s):
    if not isinstance(s, dict):
        fail(f"{where}: expected an object with {SUMMARY}, found {s!r}")
    for k in SUMMARY:
        v = s.get(k)
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            fail(f"{where}.{k}: expected a finite number >= 0, found {v!r}")
    if not s["p50"] <= s["p95"] <= s["p99"] <= s["max"]:
        fail(f"{where}: percentiles out of order: {s}")


def main(path, suite):
    with open(path) as f:
        bench = json.load(f)
    for key in ["suite", "renderer", "gl_version", "width", "height", "cases", "shading"]:
        if key not in bench:
            fail(f"missing top-level key {key}")
    if bench["suite"] != suite:
        fail(f"suite: expected {suite}, found {bench['suite']}")
    if not bench["cases"]:
        fail("cases: expected at least one case")
    names = set()
    for i, case in enumerate(bench["cases"]):
        where = f"cases[{i}]"
        for key in ["name", "reference", "frames", "frame_ms", "segments", "psnr_db", "psnr_min_db",
                    "compared_frames", "reference_every", "clouds", "particles", "counters"]:
            if key not in case:
                fail(f"{where}: missing key {key}")
        check_summary(f"{where}.frame_ms", case["frame_ms"])
        for seg in ["outside", "approach", "inside"]:
            if seg not in case["segments"]:
                fail(f"{where}.segments: missing {seg}")
            s = case["segments"][seg]
            if "frame_ms" not in s or "psnr_db" not in s:
                fail(f"{where}.segments.{seg}: expected frame_ms and psnr_db")
            if s["frame_ms"] is not None:
                check_summary(f"{where}.segments.{seg}.frame_ms", s["frame_ms"])
        if case["reference"] is None:
            if case["psnr_db"] is not None:
                fail(f"{where}: a case without reference has psnr_db {case['psnr_db']}")
        else:
            if case["reference"] not in names:
                fail(f"{where}: reference {case['reference']} is not an earlier case")
            if case["compared_frames"] < 1:
                fail(f"{where}: expected compared frames")
            for key in ["psnr_db", "psnr_min_db"]:
                v = case[key]
                if not isinstance(v, (int, float)) or not 0 < v <= 100:
                    fail(f"{where}.{key}: expected a number in (0, 100], found {v!r}")
            if case["psnr_min_db"] > case["psnr_db"]:
                fail(f"{where}: psnr_min_db above psnr_db")
        if case["name"].startswith(("flyby_", "farfield_")):
            # The flyby cases draw through a cloud pass: every counter, a number >= 0.
            for k in COUNTERS:
                v = case["counters"].get(k)
                if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                    fail(f"{where}.counters.{k}: expected a finite number >= 0, found {v!r}")
            if case["counters"]["splat_clouds"] + case["counters"]["impostors_drawn"] <= 0:
                fail(f"{where}.counters: no cloud drawn")
        names.add(case["name"])
    methods = set()
    for i, row in enumerate(bench["shading"]):
        for key in ["method", "particles", "ms", "rel_rmse", "raster", "gamma_sr"]:
            if key not in row:
                fail(f"shading[{i}]: missing key {key}")
        if row["method"] not in ["cpu_float", "gl_readback_u8", "gl_readback_f32"]:
            fail(f"shading[{i}].method: expected cpu_float, gl_readback_u8 or gl_readback_f32, "
                 f"found {row['method']!r}")
        methods.add(row["method"])
    if bench["shading"] and methods != {"cpu_float", "gl_readback_u8", "gl_readback_f32"}:
        fail(f"shading: expected rows of cpu_float, gl_readback_u8 and gl_readback_f32, found {sorted(methods)}")
    print(f"check_bench_json: {path}: {len(bench['cases'])} cases, keys as CONTRACTS.md §6")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
