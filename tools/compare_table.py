#!/usr/bin/env python3
"""Runs `trike compare` on every thesis figure's scene (thesis, exact and
Bullet plants) and writes the README's comparison table from the runs'
compare.json: one row per scene with each plant's outcome and reach time,
the exact-vs-Bullet deviations, and Bullet's slip, contact-force and
acceleration-tracking figures.

usage: tools/compare_table.py TRIKE_BINARY OUT_DIR [--scenes DIR] [--readme README.md]

With --readme the table replaces the text between
<!-- comparison:begin --> and <!-- comparison:end -->; otherwise it is printed.
"""
import argparse
import glob
import json
import os
import subprocess
import sys

from readme_block import replace_block


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def outcome(run):
    if run["outcome"] == "reached":
        return f"reached {run['reach_time_s']:.2f} s"
    return run["outcome"]


def pair(compare, a, b):
    for p in compare["pairs"]:
        if p["plants"] == [a, b]:
            return p
    return None


def row(name, c):
    runs = c["runs"]
    cells = [name] + [outcome(runs[p]) if p in runs else "-" for p in ("thesis", "exact", "bullet")]
    for a in ("thesis", "exact"):
        p = pair(c, a, "bullet")
        cells.append("-" if p is None else f"{p['position_rms_m']:.2f} / {p['position_max_m']:.2f}")
    p = pair(c, "exact", "bullet")
    cells.append("-" if p is None else fmt(p["heading_rms_rad"]))
    cells.append("-" if p is None else fmt(p["reach_time_difference_s"]))
    b = c.get("bullet")
    if b:
        cells += [f"{b['max_lateral_slip_mps']:.1e}", fmt(b["contact_G_vs_block_b_rms_N"]),
                  f"{b['accel_residual_rms_mps2']:.2f} / {b['accel_cmd_rms_mps2']:.2f}"]
    else:
        cells += ["-", "-", "-"]
    return "| " + " | ".join(cells) + " |"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trike")
    ap.add_argument("out_dir")
    ap.add_argument("--scenes", default=os.path.join(os.path.dirname(__file__), "..", "scenes"))
    ap.add_argument("--readme")
    args = ap.parse_args()

    lines = [
        "| scene | thesis | exact | Bullet | thesis-Bullet position RMS / max (m) | exact-Bullet position RMS / max (m)"
        " | exact-Bullet heading RMS (rad) | exact - Bullet reach time (s) | Bullet max lateral slip (m/s)"
        " | Bullet G vs Block B RMS (N) | accel residual / command RMS (m/s^2) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for scene in sorted(glob.glob(os.path.join(args.scenes, "fig*.toml"))):
        name = os.path.splitext(os.path.basename(scene))[0]
        out = os.path.join(args.out_dir, name)
        subprocess.run([args.trike, "compare", scene, "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "compare.json")) as f:
            lines.append(row(name, json.load(f)))
    table = "\n".join(lines) + "\n"

    if args.readme:
        replace_block(args.readme, "comparison", table)
    else:
        sys.stdout.write(table)


if __name__ == "__main__":
    main()
