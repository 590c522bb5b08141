"""Checks an accuracy.json of `sim_demo accuracy` (issue #8 part 1): every row has the keys
setting, value, ms, rel_rmse (or psnr_db) and pareto; `pareto` agrees with the definition (no
other row of the same setting is no slower and no less accurate, and better in one, the error
being rel_rmse or, for rows with psnr_db, -psnr_db); every setting group has at least one row on
its front and names its default; the cloud pass groups (psnr_db rows) are measured when a GL
context started, else say why in "missing"; report.md beside it has a section per group."""
import json
import math
import os
import sys

GROUPS = ["raster", "shading_method", "particles", "scattering", "gamma_sr", "reshade_threshold_deg"]
# The cloud pass groups: rows with psnr_db, measured only with a GL context.
PASS_GROUPS = [
    "impostor_tolerance_deg",
    "regeneration_pixel_budget",
    "impostor_max_resolution",
    "near_offscreen_scale",
]


def fail(message):
    print(f"check_accuracy_json: {message}")
    sys.exit(1)


def number(where, v):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
        fail(f"{where}: expected a finite number >= 0, found {v!r}")
    return float(v)


def error(row):
    """Smaller is better: rel_rmse, or -psnr_db (AccuracyStudy.h's accuracyRowError)."""
    return -row["psnr_db"] if "psnr_db" in row else row["rel_rmse"]


def main(path):
    with open(path) as f:
        study = json.load(f)
    for key in ["rows", "settings", "not_measured", "gl"]:
        if key not in study:
            fail(f"missing top-level key {key}")
    rows = study["rows"]
    by_setting = {}
    for i, row in enumerate(rows):
        where = f"rows[{i}]"
        for key in ["setting", "value", "ms", "pareto"]:
            if key not in row:
                fail(f"{where}: missing key {key}")
        if "rel_rmse" not in row and "psnr_db" not in row:
            fail(f"{where}: expected rel_rmse or psnr_db")
        if not isinstance(row["pareto"], bool):
            fail(f"{where}.pareto: expected true or false, found {row['pareto']!r}")
        number(f"{where}.ms", row["ms"])
        if "psnr_db" in row:
            number(f"{where}.psnr_db", row["psnr_db"])
        else:
            number(f"{where}.rel_rmse", row["rel_rmse"])
        by_setting.setdefault(row["setting"], []).append(row)
    groups = {g["setting"]: g for g in study["settings"]}
    measured = list(GROUPS)
    for name in PASS_GROUPS:
        if name not in groups:
            fail(f"settings: missing group {name}")
        if study["gl"] is None:
            if "missing" not in groups[name]:
                fail(f"{name}: no GL context and no 'missing' entry saying so")
            if name in by_setting:
                fail(f"{name}: rows without a GL context")
        else:
            measured.append(name)
            if any("psnr_db" not in r for r in by_setting.get(name, [])):
                fail(f"{name}: expected psnr_db in every row")
    for name in measured:
        if name not in groups:
            fail(f"settings: missing group {name}")
        if name not in by_setting:
            fail(f"rows: no row for {name}")
        group = groups[name]
        for key in ["cloud", "camera", "sun", "reference", "ms_measures", "error", "default"]:
            if key not in group:
                fail(f"settings[{name}]: missing key {key}")
        members = by_setting[name]
        for r in members:
            dominated = any(
                q is not r and q["ms"] <= r["ms"] and error(q) <= error(r)
                and (q["ms"] < r["ms"] or error(q) < error(r)) for q in members)
            if r["pareto"] == dominated:
                fail(f"{name} {r['value']!r}: pareto is {r['pareto']} but it is "
                     f"{'dominated' if dominated else 'not dominated'}")
        if not any(r["pareto"] for r in members):
            fail(f"{name}: no row on the Pareto front")
        if not any(r["value"] == group["default"] for r in members):
            fail(f"{name}: the default {group['default']!r} has no row")
    # The GPU rows are measured when a GL context started, else listed as missing.
    methods = {r["value"] for r in by_setting["shading_method"]}
    if "cpu_float" not in methods:
        fail("shading_method: no cpu_float row")
    if study["gl"] is not None and not {"gl_readback_u8", "gl_readback_f32"} <= methods:
        fail("shading_method: a GL context started but the GPU rows are missing")
    if study["gl"] is None and "missing" not in groups["shading_method"]:
        fail("shading_method: no GL context and no 'missing' entry saying so")
    listed = [m["setting"] for m in study["not_measured"]]
    for name in GROUPS + PASS_GROUPS:
        if name in listed:
            fail(f"not_measured: {name} is listed, but it is a measured group")
    report = os.path.join(os.path.dirname(path), "report.md")
    with open(report) as f:
        text = f.read()
    for name in GROUPS + PASS_GROUPS:
        if f"(`{name}`)" not in text:
            fail(f"report.md: no section for {name}")
    print(f"check_accuracy_json: {len(rows)} rows in {len(measured)} measured groups ok")


if __name__ == "__main__":
    main(sys.argv[1])
