#!/usr/bin/env python3
"""Sweep the impedance stiffness K of a scene, plot the reach time against K
and save the figure as a PNG.

    PYTHONPATH=build/python python3 examples/sweep_stiffness.py --out out/sweep_K.png

The runs go to a thread pool: trike.run releases the GIL, so they run in
parallel. matplotlib (Debian's python3-matplotlib) is optional: without it
the table is printed and no figure is written.
"""

import argparse
import concurrent.futures
import os
import sys

import numpy as np

import trike

here = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default=os.path.join(here, "..", "scenes", "fig5_1b.toml"))
    ap.add_argument("--plants", default="thesis,exact", help="comma-separated: thesis, exact, bullet")
    ap.add_argument("--k-min", type=float, default=1.0, help="smallest K, N/m")
    ap.add_argument("--k-max", type=float, default=3.0, help="largest K, N/m")
    ap.add_argument("--count", type=int, default=9, help="values of K")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="sweep_stiffness.png", help="PNG to write")
    args = ap.parse_args()

    base = trike.Scene.load(args.scene)
    plants = args.plants.split(",")
    stiffnesses = np.linspace(args.k_min, args.k_max, args.count)

    def one(job):
        plant, k = job
        scene = base.copy()
        scene.set("controller.stiffness_N_per_m", float(k))  # same key and checks as a sweep file's axis
        return trike.run(scene, plant).summary

    jobs = [(p, k) for p in plants for k in stiffnesses]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        summaries = dict(zip(jobs, pool.map(one, jobs)))

    print(f"{'plant':8} {'K_N_per_m':>10} {'outcome':>9} {'reach_time_s':>13}")
    for (plant, k), s in summaries.items():
        reach = s["reach_time_s"]
        print(f"{plant:8} {k:10.3f} {s['outcome']:>9} {f'{reach:.2f}' if reach is not None else '-':>13}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no figure written (Debian: python3-matplotlib)", file=sys.stderr)
        return 0

    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    for plant in plants:
        reach = [summaries[(plant, k)]["reach_time_s"] for k in stiffnesses]
        ax.plot(stiffnesses, [np.nan if r is None else r for r in reach], "o-", label=plant)
    ax.set_xlabel("impedance stiffness K (N/m)")
    ax.set_ylabel("reach time (s)")
    ax.set_title(f"{base.name}: reach time against K")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out)
    print(f"figure: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
