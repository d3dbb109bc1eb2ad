#!/usr/bin/env python3
"""Runs every thesis figure's scene on the analytic plants and writes the
README's reproduction table from the runs' summary.json and trajectory.csv.

usage: tools/reproduce.py TRIKE_BINARY OUT_DIR [--readme README.md]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

# What Chapter V reports for each figure.
FIGURES = [
    ("fig5_1a", "5.1a", "ideal", "none", "quasi-straight path"),
    ("fig5_1b", "5.1b", "realistic", "none", "curved path, reached in 65 s"),
    ("fig5_4a", "5.4a", "ideal", "1, B_r = 0", "avoids and reaches"),
    ("fig5_4b", "5.4b", "realistic", "1, B_r = 0", "longer, wider curve, reached in 77.21 s"),
    ("fig5_7a", "5.7a", "ideal", "1, B_r = 1", "smoother, slower than 5.4a"),
    ("fig5_7b", "5.7b", "realistic", "1, B_r = 1", "reached in 92.47 s"),
    ("fig5_10a", "5.10a", "ideal", "3, B_r = 1", "smooth path"),
    ("fig5_10b", "5.10b", "realistic", "3, B_r = 1", "distorted path, reached in 112.08 s"),
    ("fig5_13", "5.13", "realistic", "2, 1 m apart", "caught between the obstacles"),
]
PLANTS = ["thesis", "exact"]


def max_deviation_from_line(path, a, b):
    ux, uy = b[0] - a[0], b[1] - a[1]
    n = math.hypot(ux, uy)
    ux, uy = ux / n, uy / n
    worst = 0.0
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            dx, dy = float(row["x_m"]) - a[0], float(row["y_m"]) - a[1]
            worst = max(worst, abs(dx * uy - dy * ux))
    return worst


def cell(summary, deviation):
    outcome = summary["outcome"]
    if outcome == "reached":
        text = "reached %.2f s" % summary["reach_time_s"]
    else:
        text = outcome
    return "%s; dev %.2f m" % (text, deviation)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trike")
    ap.add_argument("out")
    ap.add_argument("--readme")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    available = [p for p in PLANTS]
    rows = []
    for scene, label, steering, obstacles, reported in FIGURES:
        cells = []
        for plant in available:
            out = os.path.join(args.out, scene, plant)
            cmd = [args.trike, "run", os.path.join(root, "scenes", scene + ".toml"), "--plant", plant, "--out", out]
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if proc.returncode != 0:
                sys.exit("reproduce: %s failed (%d): %s" % (" ".join(cmd), proc.returncode, proc.stderr.strip()))
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            start = summary["scene"]["start_position_m"]
            goal = summary["scene"]["goal_position_m"]
            cells.append(cell(summary, max_deviation_from_line(os.path.join(out, "trajectory.csv"), start, goal)))
        rows.append("| %s | %s | %s | %s | %s |" % (label, steering, obstacles, reported, " | ".join(cells)))

    header = ("| Fig. | steering | obstacles | thesis reports | " + " | ".join("trike `%s`" % p for p in available) +
              " |\n|---|---|---|---|" + "---|" * len(available))
    table = header + "\n" + "\n".join(rows) + "\n"
    print(table)
    if args.readme:
        with open(args.readme) as f:
            text = f.read()
        begin, end = "<!-- reproduction:begin -->", "<!-- reproduction:end -->"
        i, j = text.index(begin) + len(begin), text.index(end)
        with open(args.readme, "w") as f:
            f.write(text[:i] + "\n" + table + text[j:])


if __name__ == "__main__":
    main()
