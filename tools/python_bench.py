#!/usr/bin/env python3
"""Times a Bullet run from Python against the same run from the trike
command, and writes the README's table (between <!-- python:begin --> and
<!-- python:end -->) with --write.

    tools/python_bench.py --build build [--scene scenes/fig5_4b.toml] [--repeats 5] [--write]

Both sides do the same work: build the plant, run the scene closed loop on
Bullet, write trajectory.csv, summary.json and scene.toml. Timed inside the
process (C++: trike batch's per-run wall time; Python: trike.run(...).write(...))
and as whole processes:
    C++:    trike run SCENE --plant bullet --out DIR
    Python: python3 -c "import trike; trike.run(trike.Scene.load(SCENE), 'bullet').write(DIR)"
The Python process also reports the time of `import trike` and of reading the
trajectory as NumPy arrays. Runs alternate between the sides; the table gives
medians. Timing belongs here, never in a test.
"""

import argparse
import datetime
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

PY_RUN = """
import sys, time, json
t0 = time.perf_counter()
import trike
t1 = time.perf_counter()
scene = trike.Scene.load(sys.argv[1])
t2 = time.perf_counter()
run = trike.run(scene, "bullet")
t3 = time.perf_counter()
run.write(sys.argv[2])
t4 = time.perf_counter()
trajectory = run.trajectory
summary = run.summary
t5 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "run_s": t3 - t2, "run_write_s": t4 - t2, "convert_s": t5 - t4,
                  "rows": len(run), "outcome": summary["outcome"]}))
"""


def timed(cmd, env=None):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    elapsed = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"python_bench: {' '.join(cmd)} failed: {p.stderr}")
    return elapsed, p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--scene", default=os.path.join(root, "scenes", "fig5_4b.toml"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--python", default=sys.executable, help="interpreter with NumPy (the one the module was built for)")
    ap.add_argument("--write", action="store_true", help="replace the table in README.md")
    args = ap.parse_args()

    import json
    trike_exe = os.path.join(args.build, "src", "cli", "trike")
    env = dict(os.environ, PYTHONPATH=os.path.join(args.build, "python"))
    cpp, py, inside, cpp_inside = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.repeats):
            t, _ = timed([trike_exe, "run", args.scene, "--plant", "bullet", "--out", os.path.join(tmp, f"c{i}")])
            cpp.append(t)
            # The same run inside the C++ process: trike batch's wall time of a run covers building the
            # plant, the run and writing its files, as run_write_s does on the Python side.
            batch = os.path.join(tmp, f"b{i}")
            timed([trike_exe, "batch", args.scene, "--plants", "bullet", "--jobs", "1", "--quiet", "--out", batch])
            with open(os.path.join(batch, "results.csv")) as f:
                header = f.readline().strip().split(",")
                row = f.readline().strip().split(",")
            cpp_inside.append(float(row[header.index("wall_time_s")]))
            t, out = timed([args.python, "-c", PY_RUN, args.scene, os.path.join(tmp, f"p{i}")], env=env)
            py.append(t)
            inside.append(json.loads(out))
        for f in ("trajectory.csv", "summary.json"):
            with open(os.path.join(tmp, "c0", f), "rb") as a, open(os.path.join(tmp, "p0", f), "rb") as b:
                if a.read() != b.read():
                    sys.exit(f"python_bench: {f} differs between the two sides")

    c, p = statistics.median(cpp), statistics.median(py)
    c_in = statistics.median(cpp_inside)
    p_in = statistics.median(d["run_write_s"] for d in inside)
    run_s = statistics.median(d["run_s"] for d in inside)
    convert_s = statistics.median(d["convert_s"] for d in inside)
    import_s = statistics.median(d["import_s"] for d in inside)
    commit = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = re.search(r"model name\s*:\s*(.*)", f.read()).group(1)
    except (OSError, AttributeError):
        pass
    scene = os.path.relpath(args.scene, root)
    lines = [
        f"Measured by `tools/python_bench.py` on {datetime.date.today()}, commit {commit}: {cpu}, "
        f"{os.cpu_count()} cores, Python {platform.python_version()}; {scene} on Bullet "
        f"({inside[0]['rows']} control periods, {inside[0]['outcome']}); medians of {args.repeats} alternating runs "
        "per row. Every row builds the plant, runs the scene and writes the same three files (byte-identical "
        "between C++ and Python); the process rows add starting the process and loading the scene.",
        "",
        "| Bullet run | wall time | against C++ |",
        "|---|---:|---:|",
        f"| the run in C++ (`trike batch`'s wall time of the run: plant, run, files) | {c_in:.3f} s | 1.000 |",
        f"| the run from Python (`trike.run(scene, \"bullet\").write(dir)`) | {p_in:.3f} s | {p_in / c_in:.3f} |",
        f"| process `trike run --plant bullet` | {c:.3f} s | {c / c_in:.3f} |",
        f"| process `python3 -c \"import trike; ...\"` (the same, with the interpreter and `import trike`) | "
        f"{p:.3f} s | {p / c_in:.3f} |",
        "",
        f"Inside the Python process: `import trike` (NumPy with it) {import_s * 1e3:.0f} ms, `trike.run` alone "
        f"{run_s:.3f} s; reading the trajectory as NumPy arrays and the summary as a dict afterwards "
        f"{convert_s * 1e3:.1f} ms.",
    ]
    table = "\n".join(lines)
    print(table)
    if args.write:
        path = os.path.join(root, "README.md")
        text = open(path).read()
        begin, end = "<!-- python:begin -->", "<!-- python:end -->"
        if begin not in text or end not in text:
            sys.exit("python_bench: README.md has no python:begin/end markers")
        text = text[:text.index(begin) + len(begin)] + "\n" + table + "\n" + text[text.index(end):]
        open(path, "w").write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
