#!/usr/bin/env python3
"""Runs `trike compare --laws thesis,curvature --plants exact,bullet` on the
realistic-steering figures (5.1b, 5.4b, 5.7b, 5.10b, 5.13) and writes the
README's table of the two control laws from the runs' compare.json: one row
per figure, law and plant with the outcome, reach time, forward-speed
reversals and stops, path length, minimum clearance, the infeasible part of
the command (RMS), and on the Bullet rows the exact-vs-Bullet deviation, the
contact forces G against Block B (as run, and Block B fed the feasible part)
and the realised CM acceleration against the command and its feasible part.

usage: tools/laws_table.py TRIKE_BINARY OUT_DIR [--scenes DIR] [--readme README.md]

With --readme the table replaces the text between
<!-- laws:begin --> and <!-- laws:end -->; otherwise it is printed.
"""
import argparse
import json
import os
import subprocess
import sys

from readme_block import replace_block

FIGURES = ["fig5_1b", "fig5_4b", "fig5_7b", "fig5_10b", "fig5_13"]
LAWS = ["thesis", "curvature"]
PLANTS = ["exact", "bullet"]


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def pair(compare, a, b):
    for p in compare["pairs"]:
        if p["plants"] == [a, b]:
            return p
    return None


def rows(name, c):
    out = []
    for law in LAWS:
        for plant in PLANTS:
            run = c["runs"].get(f"{plant}-{law}")
            if run is None:
                continue
            cells = [name, law, plant, run["outcome"], fmt(run["reach_time_s"]),
                     f"{run['forward_speed_reversals']} / {run['stops']}", fmt(run["path_length_m"]),
                     fmt(run["min_clearance_m"]), fmt(run["infeasible_accel_rms_mps2"], 3)]
            b = c.get("bullet_runs", {}).get(f"bullet-{law}") if plant == "bullet" else None
            p = pair(c, f"exact-{law}", f"bullet-{law}") if plant == "bullet" else None
            if p:
                cells.append(f"{p['position_rms_m']:.3f} / {fmt(p['reach_time_difference_s'])}")
            else:
                cells.append("-")
            if b:
                cells += [f"{b['contact_G_vs_block_b_rms_N']:.2f} / {b['contact_G_vs_block_b_feasible_rms_N']:.2f}",
                          f"{b['accel_residual_rms_mps2']:.3f} / {b['accel_residual_vs_feasible_rms_mps2']:.3f}"
                          f" / {b['accel_residual_vs_block_b_input_rms_mps2']:.3f}"]
            else:
                cells += ["-", "-"]
            out.append("| " + " | ".join(cells) + " |")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trike")
    ap.add_argument("out_dir")
    ap.add_argument("--scenes", default=os.path.join(os.path.dirname(__file__), "..", "scenes"))
    ap.add_argument("--readme")
    args = ap.parse_args()

    lines = [
        "| figure | law | plant | outcome | reach (s) | reversals / stops | path (m) | min clearance (m)"
        " | infeasible RMS (m/s^2) | exact-Bullet position RMS (m) / reach time exact - Bullet (s)"
        " | G vs Block B RMS (N): as run / fed feasible | accel residual RMS (m/s^2) vs command / feasible / Block B input |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name in FIGURES:
        scene = os.path.join(args.scenes, name + ".toml")
        out = os.path.join(args.out_dir, name)
        subprocess.run([args.trike, "compare", scene, "--out", out, "--laws", ",".join(LAWS),
                        "--plants", ",".join(PLANTS), "--no-figure"], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "compare.json")) as f:
            lines += rows(name, json.load(f))
    table = "\n".join(lines) + "\n"

    if args.readme:
        replace_block(args.readme, "laws", table)
    else:
        sys.stdout.write(table)


if __name__ == "__main__":
    main()
