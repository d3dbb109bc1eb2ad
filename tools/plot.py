#!/usr/bin/python3
"""Time-series figures of recorded trike runs, as PNGs.

    tools/plot.py RUN_OR_COMPARE_DIR [--out DIR] [--dpi N]

RUN_OR_COMPARE_DIR is a run directory (trajectory.csv + summary.json) or a
compare directory holding one run directory per plant (overlaid). Writes:

    position.png    T(t) and Q(t) of the CM (the thesis's Figs. 5.2/5.3)
    torque.png      drive torque tau_1(t)
    steering.png    steering angle delta(t) and the command delta_r(t)
    clearance.png   clearance of the body footprint to the nearest obstacle, with r_b
    differences.png (several plants) distance of each plant's CM from the first plant's

Uses Debian's python3-matplotlib with the Agg backend: no display needed.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLANT_ORDER = {"thesis": 0, "exact": 1, "bullet": 2}
PLANT_COLOURS = {"thesis": "#1f77b4", "exact": "#ff7f0e", "bullet": "#2ca02c"}
OTHER_COLOURS = ["#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]


class Run:
    def __init__(self, directory):
        self.dir = directory
        with open(os.path.join(directory, "summary.json")) as f:
            self.summary = json.load(f)
        self.plant = self.summary.get("plant") or os.path.basename(os.path.normpath(directory))
        # `trike compare --laws` names its runs <plant>-<law>: label them so.
        if os.path.basename(os.path.normpath(directory)).startswith(self.plant + "-"):
            self.plant = os.path.basename(os.path.normpath(directory))
        self.columns = {}
        path = os.path.join(directory, "trajectory.csv")
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = [h.strip() for h in next(reader)]
            data = [[] for _ in header]
            for line_no, row in enumerate(reader, start=2):
                if not row:
                    continue
                if len(row) != len(header):
                    sys.exit(f"{path}:{line_no}: {len(row)} fields, the header has {len(header)}")
                for i, field in enumerate(row):
                    field = field.strip()
                    # Empty field = missing (e.g. nothing sensed): NaN leaves a gap in the plot.
                    data[i].append(float(field) if field else math.nan)
        self.columns = dict(zip(header, data))
        if "t_s" not in self.columns:
            sys.exit(f"{path}: missing column t_s")

    def col(self, name):
        return self.columns.get(name)


def load_runs(directory):
    if os.path.exists(os.path.join(directory, "trajectory.csv")):
        return [Run(directory)]
    subdirs = [os.path.join(directory, d) for d in sorted(os.listdir(directory))
               if os.path.exists(os.path.join(directory, d, "trajectory.csv"))]
    if not subdirs:
        sys.exit(f"{directory}: neither a run directory nor a compare directory")
    runs = [Run(d) for d in subdirs]
    runs.sort(key=lambda r: (PLANT_ORDER.get(r.plant, 9), r.plant))
    return runs


def colour(run, index):
    return PLANT_COLOURS.get(run.plant, OTHER_COLOURS[index % len(OTHER_COLOURS)])


def style():
    plt.rcParams.update({
        "figure.dpi": 100, "font.size": 10, "axes.grid": True, "grid.color": "#e4e4e4",
        "axes.spines.top": False, "axes.spines.right": False, "legend.frameon": False,
        "lines.linewidth": 1.6,
    })


def title_of(runs):
    scene = runs[0].summary.get("scene", {}).get("name", "")
    return scene or os.path.basename(os.path.normpath(runs[0].dir))


def finish(fig, out_dir, name, dpi, written):
    fig.tight_layout()
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    written.append(path)


def plot_series(runs, panels, out_dir, name, dpi, title, written):
    """panels: list of (column, y label, optional dashed second column)."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.0, 2.4 * len(panels) + 0.4), sharex=True, squeeze=False)
    for ax, (column, label, dashed) in zip(axes[:, 0], panels):
        for i, r in enumerate(runs):
            t, y = r.col("t_s"), r.col(column)
            if y is None:
                continue
            ax.plot(t, y, color=colour(r, i), label=r.plant)
            if dashed and r.col(dashed) is not None:
                ax.plot(t, r.col(dashed), color=colour(r, i), linestyle="--", linewidth=1.0)
        if dashed:
            # One key for every plant's dashed command line.
            ax.plot([], [], color="#555555", linestyle="--", linewidth=1.0, label="command")
        ax.set_ylabel(label)
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(title, loc="left")
    axes[0, 0].legend(loc="best", fontsize=9)
    finish(fig, out_dir, name, dpi, written)


def plot_clearance(runs, out_dir, dpi, title, written):
    fig, ax = plt.subplots(figsize=(7.0, 2.8))
    for i, r in enumerate(runs):
        if r.col("clearance_m") is not None:
            ax.plot(r.col("t_s"), r.col("clearance_m"), color=colour(r, i), label=r.plant)
    rb = runs[0].summary.get("scene", {}).get("influence_radius_m")
    if rb:
        ax.axhline(rb, color="#888888", linestyle=":", linewidth=1.0, label=r"influence radius $r_b$")
    ax.axhline(0.0, color="#c0392b", linewidth=0.8)
    ax.set_ylabel("clearance (m)")
    ax.set_xlabel("t (s)")
    ax.set_title(title, loc="left")
    ax.legend(loc="best", fontsize=9)
    finish(fig, out_dir, "clearance.png", dpi, written)


def interpolate(t_ref, t, y):
    """Linear interpolation of (t, y) at the times t_ref (NaN outside)."""
    out, j = [], 0
    for tr in t_ref:
        if tr < t[0] or tr > t[-1]:
            out.append(math.nan)
            continue
        while j + 1 < len(t) and t[j + 1] < tr:
            j += 1
        if j + 1 >= len(t) or t[j + 1] == t[j]:
            out.append(y[j])
        else:
            s = (tr - t[j]) / (t[j + 1] - t[j])
            out.append(y[j] + s * (y[j + 1] - y[j]))
    return out


def plot_differences(runs, out_dir, dpi, title, written):
    ref = runs[0]
    t = ref.col("t_s")
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 5.2), sharex=True)
    for i, r in enumerate(runs[1:], start=1):
        x = interpolate(t, r.col("t_s"), r.col("x_m"))
        y = interpolate(t, r.col("t_s"), r.col("y_m"))
        d = [math.hypot(a - xr, b - yr) for a, b, xr, yr in zip(x, y, ref.col("x_m"), ref.col("y_m"))]
        axes[0].plot(t, d, color=colour(r, i), label=f"{r.plant} - {ref.plant}")
        if r.col("drive_torque_Nm") is not None and ref.col("drive_torque_Nm") is not None:
            tau = interpolate(t, r.col("t_s"), r.col("drive_torque_Nm"))
            axes[1].plot(t, [a - b for a, b in zip(tau, ref.col("drive_torque_Nm"))], color=colour(r, i),
                         label=f"{r.plant} - {ref.plant}")
    axes[0].set_ylabel("CM distance (m)")
    axes[1].set_ylabel(r"$\Delta\tau_1$ (N m)")
    axes[1].set_xlabel("t (s)")
    axes[0].set_title(f"{title}: plants against {ref.plant}", loc="left")
    axes[0].legend(loc="best", fontsize=9)
    finish(fig, out_dir, "differences.png", dpi, written)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", help="run directory or compare directory")
    parser.add_argument("--out", help="output directory (default: the run directory)")
    parser.add_argument("--dpi", type=int, default=150)
    args = parser.parse_args()
    if not os.path.isdir(args.run_dir):
        sys.exit(f"{args.run_dir}: not a directory")
    runs = load_runs(args.run_dir)
    out_dir = args.out or args.run_dir
    os.makedirs(out_dir, exist_ok=True)
    style()
    title = title_of(runs)
    written = []
    plot_series(runs, [("x_m", "T (m)", None), ("y_m", "Q (m)", None)], out_dir, "position.png", args.dpi, title,
                written)
    plot_series(runs, [("drive_torque_Nm", r"$\tau_1$ (N m)", None)], out_dir, "torque.png", args.dpi, title,
                written)
    plot_series(runs, [("steer_rad", r"$\delta$ (rad)", "steer_cmd_rad")], out_dir, "steering.png", args.dpi,
                title, written)
    plot_clearance(runs, out_dir, args.dpi, title, written)
    if len(runs) > 1:
        plot_differences(runs, out_dir, args.dpi, title, written)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
