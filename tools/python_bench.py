#!/usr/bin/env python3
"""Times a Bullet run from Python against the same run from the trike
command, and writes the README's table (between <!-- python:begin --> and
<!-- python:end -->) with --write.

    tools/python_bench.py --build build [--scene scenes/fig5_4b.toml] [--repeats 5] [--write]

Both sides do the same work: build the plant, run the scene closed loop on
Bullet, write trajectory.csv, summary.json and scene.toml. Timed by CPU time
(user + system; wall time beside it), as whole processes and, for Python,
inside the process around trike.run(...).write(...):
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
import resource
import statistics
import subprocess
import sys
import tempfile
import time

from readme_block import replace_block

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

PY_RUN = """
import sys, time, json
t0 = time.perf_counter()
import trike
t1 = time.perf_counter()
scene = trike.Scene.load(sys.argv[1])
t2 = time.perf_counter()
c2 = time.process_time()
run = trike.run(scene, "bullet")
t3 = time.perf_counter()
run.write(sys.argv[2])
t4 = time.perf_counter()
c4 = time.process_time()
trajectory = run.trajectory
summary = run.summary
t5 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "run_s": t3 - t2, "run_write_s": t4 - t2, "run_write_cpu_s": c4 - c2, "convert_s": t5 - t4,
                  "rows": len(run), "outcome": summary["outcome"]}))
"""


def timed(cmd, env=None):
    """Runs cmd; returns (wall s, CPU s of the child: user + system, all threads), stdout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    elapsed = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"python_bench: {' '.join(cmd)} failed: {p.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu, p.stdout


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
    cpp, py, inside = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.repeats):
            wall, cpu, _ = timed([trike_exe, "run", args.scene, "--plant", "bullet", "--out", os.path.join(tmp, f"c{i}")])
            cpp.append((wall, cpu))
            wall, cpu, out = timed([args.python, "-c", PY_RUN, args.scene, os.path.join(tmp, f"p{i}")], env=env)
            py.append((wall, cpu))
            inside.append(json.loads(out))
        for f in ("trajectory.csv", "summary.json"):
            with open(os.path.join(tmp, "c0", f), "rb") as a, open(os.path.join(tmp, "p0", f), "rb") as b:
                if a.read() != b.read():
                    sys.exit(f"python_bench: {f} differs between the two sides")

    med = statistics.median
    c_wall, c_cpu = med(w for w, _ in cpp), med(c for _, c in cpp)
    p_wall, p_cpu = med(w for w, _ in py), med(c for _, c in py)
    in_wall = med(d["run_write_s"] for d in inside)
    in_cpu = med(d["run_write_cpu_s"] for d in inside)
    convert_s = med(d["convert_s"] for d in inside)
    import_s = med(d["import_s"] for d in inside)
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
        f"({inside[0]['rows']} control periods, {inside[0]['outcome']}); medians of {args.repeats} alternating runs. "
        "Each builds the plant, runs the scene and writes the same three files (byte-identical between C++ and "
        "Python). CPU time (user + system) is the measure: the machine is shared, and wall time moves with "
        "the load of other processes.",
        "",
        "| Bullet run | CPU time | against C++ | wall time |",
        "|---|---:|---:|---:|",
        f"| C++: the process `trike run --plant bullet` | {c_cpu:.3f} s | 1.000 | {c_wall:.3f} s |",
        f"| Python: `trike.run(scene, \"bullet\").write(dir)`, inside the process | {in_cpu:.3f} s | "
        f"{in_cpu / c_cpu:.3f} | {in_wall:.3f} s |",
        f"| Python: the whole process, with the interpreter and `import trike` | {p_cpu:.3f} s | "
        f"{p_cpu / c_cpu:.3f} | {p_wall:.3f} s |",
        "",
        f"`import trike` (NumPy with it) takes {import_s * 1e3:.0f} ms; reading the run's trajectory as NumPy "
        f"arrays and its summary as a dict afterwards {convert_s * 1e3:.1f} ms.",
    ]
    table = "\n".join(lines)
    print(table)
    if args.write:
        replace_block(os.path.join(root, "README.md"), "python", table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
