#!/usr/bin/env python3
"""Runs the scenes beyond the thesis (scenes/worlds/: a corridor with a
doorway, a room with the goal behind a wall, the U-shaped trap, a box field)
on every plant with both sensors, as the worlds regression set does
(`trike batch` over tests/regression/worlds/*_sensors.toml, `--plants all`),
and writes the README's table from the runs' summary.json: one row per
scene, plant and sensor with the outcome, reach time and minimum clearance,
and on raycast rows the discretisation error of range sensing (RMS and max
over the run of |the ring's nearest hit on an obstacle - its true nearest
surface point|, over the obstacles both the ring and the exact sensor see
within range), the same for the range (ring's range - true range), and
the share of the exact sensor's sightings that no ray sees.

usage: tools/worlds_table.py TRIKE_BINARY OUT_DIR [--jobs N] [--readme README.md]

With --readme the table replaces the text between
<!-- worlds:begin --> and <!-- worlds:end -->; otherwise it is printed.
"""
import argparse
import glob
import json
import os
import subprocess
import sys

from readme_block import replace_block

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PLANTS = ["thesis", "exact", "bullet"]
SENSORS = ["exact", "raycast"]


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trike")
    ap.add_argument("out_dir")
    ap.add_argument("--jobs", default=os.environ.get("TRIKE_JOBS", "2"))
    ap.add_argument("--readme")
    args = ap.parse_args()
    trike = os.path.abspath(args.trike)
    out_dir = os.path.abspath(args.out_dir)

    # Relative, bytewise-sorted sweep paths: the run ids do not depend on
    # where the repository lies (as tools/regression.sh runs them).
    sweeps = sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "tests/regression/worlds/*_sensors.toml")))
    cmd = [trike, "batch", "--out", out_dir, "--jobs", str(args.jobs), "--plants", "all"]
    for s in sweeps:
        cmd += ["--sweep", s]
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL)

    rows = []
    with open(os.path.join(out_dir, "results.json")) as f:
        results = json.load(f)
    for r in results["rows"]:
        with open(os.path.join(out_dir, "runs", r["id"], r["plant"], "summary.json")) as f:
            s = json.load(f)
        sensor = s["settings"]["sensor"]["kind"]
        scene = os.path.splitext(os.path.basename(s["scene"]["source"]))[0]
        cells = [scene, r["plant"], sensor, s["outcome"], fmt(s["reach_time_s"]), fmt(s["min_clearance_m"], 3)]
        if sensor == "raycast":
            seen = s["sensed_point_pairs"] + s["sensed_point_missed"]
            cells += [f"{fmt(s['sensed_point_error_rms_m'], 3)} / {fmt(s['sensed_point_error_max_m'], 3)}",
                      f"{fmt(s['sensed_range_error_rms_m'], 3)} / {fmt(s['sensed_range_error_max_m'], 3)}",
                      f"{100.0 * s['sensed_point_missed'] / seen:.1f}" if seen else "-"]
        else:
            cells += ["-", "-", "-"]
        key = (scene, PLANTS.index(r["plant"]), SENSORS.index(sensor))
        rows.append((key, "| " + " | ".join(cells) + " |"))

    lines = [
        "| scene | plant | sensor | outcome | reach (s) | min clearance (m)"
        " | sensed point error RMS / max (m) | sensed range error RMS / max (m) | sightings missed by the rays (%) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    lines += [line for _, line in sorted(rows)]
    table = "\n".join(lines) + "\n"

    if args.readme:
        replace_block(args.readme, "worlds", table)
    else:
        sys.stdout.write(table)


if __name__ == "__main__":
    main()
