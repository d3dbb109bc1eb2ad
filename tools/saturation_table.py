#!/usr/bin/env python3
"""The README's actuator-saturation table: the thesis's Ch. VI proposal
(Cartesian force rescaling against the drive's torque limit) against plain
clipping, from runs of the trike binary.

For Fig. 5.4b, Fig. 5.10b and the initial-heading sweep of Fig. 5.1b
(tests/regression/headings_sweep.toml) under the thesis law, and Fig. 5.4b
and 5.10b under the curvature law, on the exact plant and on Bullet:
  1. the unsaturated run (no limits);
  2. robot.max_drive_torque_Nm at 100 %, 50 % and 25 % of the exact plant's
     unsaturated peak |tau_1| for that scene (one actuator for both plants),
     with controller.saturation = clip and rescale; on the two obstacle
     figures also rescale_repulsion_first, which measures whether the
     repulsion should keep priority (without obstacles the two are the same).
Each saturated row gives the outcome, reach time, minimum clearance, the
path's deviation from the same plant's unsaturated run (the largest distance
from a point of the path to the unsaturated path, a polyline: a geometric
measure, blind to a slower traversal of the same path) and the time the drive
was saturated (drive_saturated_fraction times the simulated time).

usage: tools/saturation_table.py TRIKE_BINARY OUT_DIR [--jobs N] [--readme README.md]
(needs NumPy, as the Python tests do: tools/install-deps.sh)

All runs go through `trike batch` (two batches: the unsaturated runs, then
the saturated ones), --jobs 2 by default; an existing OUT_DIR is resumed. With --readme the table replaces the
text between <!-- saturation:begin --> and <!-- saturation:end -->.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import numpy as np

from readme_block import replace_block

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLANTS = ["exact", "bullet"]
LEVELS = [1.0, 0.5, 0.25]
HEADINGS = [0, 45, 90, 135, 180, 225, 270, 315]


def cases():
    """(label, base scene, extra axes, modes)."""
    modes = ["clip", "rescale", "rescale_repulsion_first"]
    out = [("fig5_4b", "scenes/fig5_4b.toml", {}, modes),
           ("fig5_10b", "scenes/fig5_10b.toml", {}, modes),
           ("fig5_4b curvature", "scenes/fig5_4b.toml", {"controller.law": ["curvature"]}, modes),
           ("fig5_10b curvature", "scenes/fig5_10b.toml", {"controller.law": ["curvature"]}, modes)]
    for h in HEADINGS:
        out.append((f"fig5_1b {h}°", "scenes/fig5_1b.toml", {"start.heading_deg": [float(h)]}, ["clip", "rescale"]))
    return out


def toml_value(v):
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(float(v))


def write_sweep(path, base, axes):
    with open(path, "w") as f:
        f.write(f"base = {json.dumps(os.path.join(ROOT, base))}\n\n[axes]\n")
        for key, values in axes.items():
            f.write(f"{json.dumps(key)} = {toml_value(values)}\n")


def batch(trike, sweeps, out, jobs):
    args = [trike, "batch"] + [a for s in sweeps for a in ("--sweep", s)]
    args += ["--plants", ",".join(PLANTS), "--jobs", str(jobs), "--out", out]
    if os.path.exists(os.path.join(out, "batch.json")):
        args.append("--resume")  # an interrupted table goes on where it stopped
    # Exit 1 is a run that did not reach or an [expect] of a thesis-plant
    # scene: the table reports outcomes, it does not judge them.
    r = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode not in (0, 1):
        sys.exit(f"trike batch failed ({r.returncode}):\n{r.stderr}")
    with open(os.path.join(out, "results.csv"), newline="") as f:
        return list(csv.DictReader(f))


def run_dir(out, row):
    hits = glob.glob(os.path.join(out, "runs", row["id"], row["plant"]))
    if len(hits) != 1:
        sys.exit(f"{out}: no run directory for {row['id']} on {row['plant']}")
    return hits[0]


def path_xy(directory):
    with open(os.path.join(directory, "trajectory.csv"), newline="") as f:
        r = csv.DictReader(f)
        xy = np.array([[float(row["x_m"]), float(row["y_m"])] for row in r])
    # Every 10th row (0.1 s, at most a few cm of path) and the last: a chord
    # of 3 cm on a 1 m radius is 0.1 mm from the arc.
    return np.vstack([xy[::10], xy[-1:]])


def max_distance_to_polyline(points, polyline):
    """Largest distance from any of `points` to the polyline (segments)."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    ab2 = np.maximum((ab * ab).sum(axis=1), 1e-300)
    worst = 0.0
    for chunk in np.array_split(points, max(1, len(points) // 500)):
        ap = chunk[:, None, :] - a[None, :, :]
        t = np.clip((ap * ab[None, :, :]).sum(axis=2) / ab2[None, :], 0.0, 1.0)
        d = np.linalg.norm(ap - t[:, :, None] * ab[None, :, :], axis=2).min(axis=1)
        worst = max(worst, float(d.max()))
    return worst


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trike")
    ap.add_argument("out")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--readme")
    args = ap.parse_args()
    trike = os.path.abspath(args.trike)
    os.makedirs(args.out, exist_ok=True)
    sweeps_dir = os.path.join(args.out, "sweeps")
    os.makedirs(sweeps_dir, exist_ok=True)

    # 1. Unsaturated runs.
    free_sweeps = []
    for i, (label, base, axes, _) in enumerate(cases()):
        path = os.path.join(sweeps_dir, f"free_{i}.toml")
        write_sweep(path, base, axes or {"robot.frame_mass_kg": [20.0]})  # an axis at its default: the plain scene
        free_sweeps.append(path)
    free_out = os.path.join(args.out, "free")
    free_rows = batch(trike, free_sweeps, free_out, args.jobs)
    # Rows are matched to cases by the scene and the swept heading.
    def label_of(row):
        if row["scene"].startswith("fig5_1b"):
            return f"fig5_1b {int(float(row['start.heading_deg']))}°"
        return row["scene"] + (" curvature" if row.get("controller.law") == "curvature" else "")

    free = {}
    for row in free_rows:
        d = run_dir(free_out, row)
        free[(label_of(row), row["plant"])] = {"row": row, "xy": path_xy(d), "summary": summary(d)}

    # 2. Saturated runs at fractions of the exact plant's unsaturated peak.
    sat_sweeps = []
    for i, (label, base, axes, modes) in enumerate(cases()):
        peak = free[(label, "exact")]["summary"]["max_abs_drive_torque_Nm"]
        sat_axes = dict(axes)
        sat_axes["robot.max_drive_torque_Nm"] = [level * peak for level in LEVELS]
        sat_axes["controller.saturation"] = modes
        path = os.path.join(sweeps_dir, f"saturated_{i}.toml")
        write_sweep(path, base, sat_axes)
        sat_sweeps.append(path)
    sat_out = os.path.join(args.out, "saturated")
    sat_rows = batch(trike, sat_sweeps, sat_out, args.jobs)

    lines = ["| scene | plant | τ_max | saturation | outcome | reach time s | min clearance m | path deviation m | drive saturated s |",
             "|---|---|---:|---|---|---:|---:|---:|---:|"]
    records = []
    for label, base, axes, modes in cases():
        peak = free[(label, "exact")]["summary"]["max_abs_drive_torque_Nm"]
        for plant in PLANTS:
            f = free[(label, plant)]
            s = f["summary"]
            lines.append(f"| {label} | {plant} | none ({peak:.2f} N m peak) | - | {s['outcome']} | "
                         f"{fmt(s['reach_time_s'], 1)} | {fmt(s['min_clearance_m'], 3)} | - | - |")
            for level in LEVELS:
                for mode in modes:
                    matches = [r for r in sat_rows if label_of(r) == label and r["plant"] == plant
                               and r["controller.saturation"] == mode
                               and abs(float(r["robot.max_drive_torque_Nm"]) - level * peak) <= 1e-9 * peak]
                    if len(matches) != 1:
                        sys.exit(f"{label} {plant} {level} {mode}: {len(matches)} runs")
                    d = run_dir(sat_out, matches[0])
                    ss = summary(d)
                    deviation = max_distance_to_polyline(path_xy(d), f["xy"])
                    saturated_s = ss["drive_saturated_fraction"] * ss["simulated_time_s"]
                    records.append({"scene": label, "plant": plant, "level": level, "mode": mode,
                                    "outcome": ss["outcome"], "reach_time_s": ss["reach_time_s"],
                                    "free_reach_time_s": s["reach_time_s"],
                                    "min_clearance_m": ss["min_clearance_m"],
                                    "free_min_clearance_m": s["min_clearance_m"],
                                    "path_deviation_m": deviation, "drive_saturated_s": saturated_s})
                    lines.append(f"| {label} | {plant} | {int(level * 100)} % ({level * peak:.3f} N m) | {mode} | "
                                 f"{ss['outcome']} | {fmt(ss['reach_time_s'], 1)} | {fmt(ss['min_clearance_m'], 3)} | "
                                 f"{deviation:.3f} | {saturated_s:.1f} |")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "saturation.json"), "w") as f:
        json.dump(records, f, indent=1)
    print(table)
    if args.readme:
        replace_block(args.readme, "saturation", table)


if __name__ == "__main__":
    main()
