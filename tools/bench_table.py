#!/usr/bin/env python3
"""The performance table of tools/bench.sh, from the files its run left in
WORK: one Google Benchmark JSON per binary (NAME.json, NAME.mp4.json for the
videos), batch.json (batch scaling) and, when measured, sweep.json; machine.json
names the machine and the commit. Prints Markdown; with --readme FILE splices
it between FILE's performance markers (tools/readme_block.py).

    tools/bench_table.py WORK [--readme README.md]

Each aim's row sets trike's number beside its baseline measured in the same
run: medians of the CPU time per iteration over interleaved repetitions (the
machine may be shared: CPU time moves less with other load than wall time).
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from readme_block import replace_block  # noqa: E402

SWEEP_AIM_S = 240.0  # issue aim: 10 000 runs of the fig5_4b sweep on thesis and exact, 2 cores, <= 4 min
VIDEO_AIMS_S = {"0": 8.0, "1": 25.0}  # 90 s run to a 30 fps MP4: top view <= 8 s, chase view <= 25 s


def load(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def num(x):
    """Three significant figures, at most, in plain notation."""
    if x >= 100:
        return str(round(x))
    if x >= 10:
        return f"{x:.1f}"
    return f"{x:.3g}"


def rows_of(bench):
    """name -> the benchmark's median row (or its only row without repetitions)."""
    out = {}
    for b in bench.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                out[b["run_name"]] = b
        else:
            out.setdefault(b["run_name"], b)
    # Registration order (interleaved repetitions report in the order they ran).
    return dict(sorted(out.items(), key=lambda kv: (kv[1].get("family_index", 0),
                                                    kv[1].get("per_family_instance_index", 0))))


def to_ns(b, key):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b[key] * scale


def fmt_time(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{num(ns / scale)} {unit}"
    return f"{num(ns)} ns"


def ratio_row(aim, trike, baseline, what, limit=1.0):
    """limit None: a row that explains another (no aim of its own)."""
    r = trike / baseline
    if limit is None:
        verdict = "(no aim: explains the row above)"
    else:
        verdict = f"≤ {limit:.1f}: " + ("met" if r <= limit else f"not met ({num(r / limit)}× the aim)")
    return f"| {aim} | {fmt_time(trike)} | {fmt_time(baseline)} ({what}) | {r:.2f} | {verdict} |"


def iterations(b):
    # An aggregate's "iterations" is its count of repetitions.
    return f"({b['iterations']})" if b.get("run_type") == "aggregate" else str(b["iterations"])


STANDARD = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "error_occurred", "error_message", "label"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("work")
    ap.add_argument("--readme")
    args = ap.parse_args()
    w = args.work
    machine = load(os.path.join(w, "machine.json"))
    benches = {}
    for f in sorted(os.listdir(w)):
        if f.startswith("trike_bench_") and f.endswith(".json"):
            benches[f[: -len(".json")]] = load(os.path.join(w, f))

    out = []
    dirty = " (with uncommitted changes)" if machine["dirty"] else ""
    out.append(f"Measured by `tools/bench.sh` on {machine['date']}, commit {machine['commit']}{dirty}: "
               f"{machine['cpu']}, {machine['cores']} cores ({machine['system']}, {machine['compiler']}); "
               f"load average before/after {machine['load_before']} / {machine['load_after']}. "
               f"Times are medians of {machine['repetitions']} interleaved repetitions.")
    out.append("")

    # --- Aims --------------------------------------------------------------
    out.append("| aim | trike | baseline, same run | ratio | aim |")
    out.append("|---|---:|---:|---:|---|")
    model = rows_of(benches.get("trike_bench_model", {}))
    if "BM_ThesisLoopStep" in model and "BM_ThesisLoopC" in model:
        out.append(ratio_row("thesis loop, one period (CPU)", to_ns(model["BM_ThesisLoopStep"], "cpu_time"),
                             to_ns(model["BM_ThesisLoopC"], "cpu_time"), "the printed loop in C, float, -O2"))
        if "BM_ThesisLoopCDouble" in model:
            out.append(ratio_row("thesis loop, one period (CPU), against the C loop in double",
                                 to_ns(model["BM_ThesisLoopStep"], "cpu_time"),
                                 to_ns(model["BM_ThesisLoopCDouble"], "cpu_time"), "the same C, double variables",
                                 limit=None))
    bullet = rows_of(benches.get("trike_bench_bullet", {}))
    if "BM_BulletBareStep" in bullet and "BM_MujocoStep" in bullet and not bullet["BM_MujocoStep"].get(
            "error_occurred"):
        out.append(ratio_row("Bullet physics step (CPU)", to_ns(bullet["BM_BulletBareStep"], "cpu_time"),
                             to_ns(bullet["BM_MujocoStep"], "cpu_time"), "MuJoCo, the exported MJCF"))
    videos = rows_of(benches.get("trike_bench_render.mp4", {}))
    for arg, view in (("0", "top"), ("1", "chase")):
        b = next((b for n, b in videos.items() if n.startswith(f"BM_Mp4Of90sRun/{arg}/")), None)
        if b is not None:
            t = to_ns(b, "real_time")
            aim = VIDEO_AIMS_S[arg] * 1e9
            # Wall time is what the user waits for; the CPU time of trike and
            # ffmpeg together says what 2 cores of its own would allow.
            cpu = b.get("cpu_s_with_ffmpeg")
            cpu_note = f" ({num(cpu)} s CPU with ffmpeg)" if cpu is not None else ""
            out.append(f"| 90 s run to a {view}-view MP4 (wall) | {fmt_time(t)}{cpu_note} | aim {fmt_time(aim)} | "
                       f"{t / aim:.2f} | ≤ 1.0: {'met' if t <= aim else 'not met'} |")
    sweep = load(os.path.join(w, "sweep.json"))
    if sweep:
        # CPU time over 2 cores: what the whole sweep takes on 2 cores of its
        # own (wall time on a shared machine measures the other work too).
        projected = sweep["cpu_s"] * sweep["fraction_inverse"] / sweep["jobs"]
        out.append(f"| 10 000-run sweep, from --shard 0/{sweep['fraction_inverse']}: CPU / 2 cores | "
                   f"{num(projected)} s | aim {num(SWEEP_AIM_S)} s | {projected / SWEEP_AIM_S:.2f} | "
                   f"≤ 1.0: {'met' if projected <= SWEEP_AIM_S else 'not met'} |")
    out.append("")
    if sweep:
        out.append(f"Sweep slice: {sweep['pairs']} pairs (run × plant) in {num(sweep['wall_s'])} s wall at --jobs "
                   f"{sweep['jobs']}, {num(sweep['pairs'] / (sweep['wall_s'] * sweep['jobs']))} pairs/s per core; "
                   f"{num(sweep['cpu_s'])} s of CPU; the whole sweep projected from its wall time: "
                   f"{num(sweep['wall_s'] * sweep['fraction_inverse'])} s.")
        out.append("")

    # --- Every benchmark ------------------------------------------------------
    out.append("| benchmark | time per iteration | CPU per iteration | iterations (repetitions) | counters |")
    out.append("|---|---:|---:|---:|---|")
    for name, bench in benches.items():
        if bench is None:
            continue
        binary = name.split(".")[0]
        for run_name, b in rows_of(bench).items():
            if b.get("error_occurred"):
                out.append(f"| {binary}: {run_name} | skipped: {b.get('error_message', '')} | | | |")
                continue
            counters = ", ".join(f"{k} = {num(v)}" for k, v in b.items()
                                 if k not in STANDARD and isinstance(v, (int, float)))
            out.append(f"| {binary}: {run_name} | {fmt_time(to_ns(b, 'real_time'))} | "
                       f"{fmt_time(to_ns(b, 'cpu_time'))} | {iterations(b)} | {counters} |")
    out.append("")

    batch = load(os.path.join(w, "batch.json"))
    if batch:
        out.append(f"Batch scaling: the {batch['scenes']} thesis scenes on every plant ({batch['plants']}), "
                   f"{batch['rows']} runs of up to 200 s simulated; results identical for both (wall-time column "
                   f"aside). Sum of the runs' own wall times at --jobs 1: {batch['own_sum_s']:.2f} s.")
        out.append("")
        out.append("| trike batch | wall time | speed-up |")
        out.append("|---|---:|---:|")
        out.append(f"| --jobs 1 | {batch['wall_s']['1']:.2f} s | 1.00 |")
        out.append(f"| --jobs 2 | {batch['wall_s']['2']:.2f} s | {batch['wall_s']['1'] / batch['wall_s']['2']:.2f} |")

    table = "\n".join(out) + "\n"
    if args.readme:
        replace_block(args.readme, "performance", table)
    sys.stdout.write(table)


if __name__ == "__main__":
    main()
