#!/usr/bin/env python3
"""Bullet's solver settings, accuracy against cost (issue 15, part 2).

usage: tools/bullet_solver_study.py [--trike PATH] [--bench PATH] [--out DIR] [--jobs N] [--write]

Accuracy: every setting of the grid below against a converged reference
(PGS to a squared correction of 1e-24 (m/s)^2, at most 1000 sweeps, at a
0.25 ms step) on
  * the closed-form tests' open-loop runs (tests/bullet_test.cpp, command
    files tests/mujoco/*_commands.csv on open ground): position after 10 s;
  * Figs. 5.1a and 5.4b (scenes/), closed loop: position after 10 s, and,
    for the settings within 1 mm there, outcome and reach time of the whole
    run.
Cost: the same settings' bare physics step in one run of
trike_bench_bullet (BM_BulletSolverStep/..., beside BM_MujocoStep): CPU per
physics step and per simulated millisecond.

The issue's test: a setting passes when its position after 10 s is within
1 mm of the reference on all four runs and its outcome and reach time
(within 0.1 s) match the reference's on both figures; the cheapest passing
setting (per simulated millisecond) that also matches the reference on every
Bullet run of the regression set's thesis.set is the one to choose. Beside
it, the solver's part alone: the same test at the setting's own step against
the converged solve at that step. The thesis set is run for the reference,
the converged solve at the default's step, the default, the cheapest setting
passing at the default's step and the most accurate settings cheaper than
the default. With --write the tables replace the text between
<!-- bullet-solver:begin --> and <!-- bullet-solver:end --> in README.md;
otherwise they are printed. Runs and the benchmark are kept in --out and
reused: delete it (or bench.json) to measure again.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import platform
import subprocess
import sys
import tomllib

from readme_block import replace_block

ROOT = pathlib.Path(__file__).resolve().parent.parent
TOLERANCE_POSITION_M = 1e-3  # the 1 mm over 10 s
TOLERANCE_REACH_S = 0.1      # the 0.1 s
HORIZON_S = 10.0

# (solver, sweeps, residual threshold (m/s)^2, physics step s); the same grid as
# BM_BulletSolverStep in tests/bench/bullet_bench.cpp.
GRID = []
for _h in (0.0005, 0.001, 0.002):
    GRID += [("pgs", it, 0.0, _h) for it in (5, 10, 20, 30, 50, 100, 200)]
    GRID += [("pgs", 200, thr, _h) for thr in (1e-6, 1e-8, 1e-10)]
    GRID += [("mlcp_dantzig", 50, 0.0, _h), ("mlcp_lemke", 50, 0.0, _h)]
# The converged reference: PGS until its largest squared correction is 1e-24
# (m/s)^2 (1e-12 m/s), at most 1000 sweeps, at a quarter of the default step.
# Beside it the same solver at each step of the grid, which splits a
# setting's error into the solver's (against the converged solve at its own
# step) and the step's.
REFERENCE = ("pgs", 1000, 1e-24, 0.00025)
STEP_REFERENCES = {h: ("pgs", 1000, 1e-24, h) for h in (0.0005, 0.001, 0.002)}
# The same at half the reference's step: how far the reference itself is from
# the limit of small steps.
REFERENCE_CHECK = ("pgs", 1000, 1e-24, 0.000125)
DEFAULT = ("pgs", 50, 0.0, 0.001)

# Open ground for the closed-form tests' runs: start at the origin heading
# +x, the goal far off the path so that no run ends before 10 s.
OPEN_GROUND = """name = "{name}"
[simulation]
duration_s = 10.0
control_period_s = 0.01
[start]
position_m = [0.0, 0.0]
heading_deg = 0.0
[goal]
position_m = [-50.0, -50.0]
[controller]
steering = "ideal"
"""
OPEN_LOOP = {"straight": "tests/mujoco/straight_commands.csv", "turn": "tests/mujoco/turn_commands.csv"}
FIGURES = ["fig5_1a", "fig5_4b"]


def name(setting):
    solver, it, thr, h = setting
    return f"{solver}/it{it}/thr{thr:g}/h{h * 1e3:g}ms"


def bullet_table(setting):
    solver, it, thr, h = setting
    return (f'[bullet]\nsolver = "{solver}"\nsolver_iterations = {it}\n'
            f"residual_threshold_m2ps2 = {thr!r}\nphysics_step_s = {h!r}\n")


def scene_text(case, setting, full):
    """The case's scene with the setting's [bullet] table; figures end at 10 s unless full."""
    if case in OPEN_LOOP:
        text = OPEN_GROUND.format(name=case)
    else:
        text = (ROOT / "scenes" / f"{case}.toml").read_text()
        if "[bullet]" in text:
            sys.exit(f"bullet_solver_study: scenes/{case}.toml has a [bullet] table; the study appends its own")
        if not full:
            if text.count("duration_s = 200.0") != 1:
                sys.exit(f"bullet_solver_study: scenes/{case}.toml: no single 'duration_s = 200.0' to shorten")
            text = text.replace("duration_s = 200.0", f"duration_s = {HORIZON_S!r}")
    return text + "\n" + bullet_table(setting)


def run_one(trike, out, case, setting, full):
    d = out / ("full" if full else "10s") / case / name(setting).replace("/", "_")
    summary = d / "run" / "summary.json"
    if not summary.exists():  # runs are deterministic: a finished one is reused
        d.mkdir(parents=True, exist_ok=True)
        (d / "scene.toml").write_text(scene_text(case, setting, full))
        if case in OPEN_LOOP:
            # The schedule's rows, and its last command again at 10 s: a replay ends at its last row.
            rows = (ROOT / OPEN_LOOP[case]).read_text().strip().splitlines()
            last = rows[-1].split(",")
            (d / "commands.csv").write_text("\n".join(rows + [",".join([f"{HORIZON_S!r}"] + last[1:])]) + "\n")
            args = [trike, "replay", str(d / "scene.toml"), "--commands", str(d / "commands.csv"),
                    "--plant", "bullet", "--out", str(d / "run")]
        else:
            args = [trike, "run", str(d / "scene.toml"), "--plant", "bullet", "--out", str(d / "run")]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"bullet_solver_study: {' '.join(args)} failed ({p.returncode}):\n{p.stderr}")
    s = json.loads(summary.read_text())
    at = None
    with open(d / "run" / "trajectory.csv") as f:
        for row in csv.DictReader(f):
            if abs(float(row["t_s"]) - HORIZON_S) < 1e-6:
                at = (float(row["x_m"]), float(row["y_m"]))
    if at is None and s["outcome"] != "diverged" and (not full or s["simulated_time_s"] >= HORIZON_S):
        sys.exit(f"bullet_solver_study: {d}: no trajectory row at t = {HORIZON_S} s")
    return {"position_m": at, "outcome": s["outcome"], "reach_time_s": s["reach_time_s"]}


def run_all(trike, out, jobs, tasks):
    """tasks: (case, setting, full) -> result, run on `jobs` processes."""
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        futures = {t: pool.submit(run_one, trike, out, *t) for t in tasks}
        return {t: f.result() for t, f in futures.items()}


def bench(path, out):
    """CPU per physics step and per simulated ms of every grid setting, and MuJoCo's step, in one run."""
    result = out / "bench.json"
    if result.exists():  # one benchmark run per study directory: delete bench.json to measure again
        data = json.loads(result.read_text())
        return data["context"], {b["name"].removeprefix("BM_BulletSolverStep/"): b for b in data["benchmarks"]}
    args = [path, "--benchmark_filter=^BM_(BulletSolverStep|MujocoStep|BulletBareStep$)",
            "--benchmark_min_time=0.3", "--benchmark_format=json", f"--benchmark_out={result}",
            "--benchmark_out_format=json"]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"bullet_solver_study: {' '.join(args)} failed:\n{p.stderr}")
    data = json.loads(result.read_text())
    cost = {}
    for b in data["benchmarks"]:
        cost[b["name"].removeprefix("BM_BulletSolverStep/")] = b
    return data["context"], cost


def toml_value(v):
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{json.dumps(k)} = {toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(v)


def setting_axes(setting):
    solver, it, thr, h = setting
    return {"bullet.solver": [solver], "bullet.solver_iterations": [it],
            "bullet.residual_threshold_m2ps2": [thr], "bullet.physics_step_s": [h]}


def thesis_set(trike, out, jobs, setting):
    """Outcome and reach time of every Bullet run of tests/regression/thesis.set under `setting`:
    the set's scenes and sweeps as sweeps of their own with the setting as one-valued axes."""
    d = out / "thesis_set" / name(setting).replace("/", "_")
    results = d / "batch" / "results.json"
    if not results.exists():
        d.mkdir(parents=True, exist_ok=True)
        sweeps = []
        words = [w for line in (ROOT / "tests/regression/thesis.set").read_text().splitlines()
                 for w in line.split("#")[0].split()]
        for i, w in enumerate(words):
            if w == "--sweep":
                src = ROOT / words[i + 1]
                sweep = tomllib.loads(src.read_text())
                sweep["base"] = str((src.parent / sweep["base"]).resolve())
            elif w.endswith(".toml") and words[i - 1] != "--sweep":  # a scene file or a glob of them
                for f in sorted(ROOT.glob(w), key=lambda f: str(f).encode()):
                    sweeps.append({"base": str(f)})
                continue
            else:
                continue
            sweeps.append(sweep)
        files = []
        for k, sweep in enumerate(sweeps):
            sweep = dict(sweep)
            sweep["axes"] = {**sweep.get("axes", {}), **setting_axes(setting)}
            text = [f"base = {toml_value(sweep.pop('base'))}"]
            for table, body in sweep.items():
                text.append(f"[{table}]")
                text += [f"{json.dumps(key)} = {toml_value(v)}" for key, v in body.items()]
            files.append(d / f"sweep{k:02d}.toml")
            files[-1].write_text("\n".join(text) + "\n")
        args = [trike, "batch", "--plants", "bullet", "--jobs", str(jobs), "--outputs", "summary", "--quiet",
                "--out", str(d / "batch")]
        for f in files:
            args += ["--sweep", str(f)]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode not in (0, 1):  # 1: an [expect] did not hold; the outcome is compared below
            sys.exit(f"bullet_solver_study: {' '.join(args)} failed ({p.returncode}):\n{p.stderr}")
    rows = json.loads(results.read_text())["rows"]
    return [(r["scene"], r["values"], r["outcome"], r["reach_time_s"]) for r in rows]


def thesis_set_agreement(runs, ref):
    """(runs, same outcome, largest reach-time difference s) of `runs` against `ref`, paired by run order."""
    if len(runs) != len(ref):
        sys.exit("bullet_solver_study: the thesis set's runs differ in number between settings")
    same, worst = 0, 0.0
    for (scene, values, outcome, reach), (scene_r, _, outcome_r, reach_r) in zip(runs, ref):
        if scene != scene_r:
            sys.exit(f"bullet_solver_study: thesis set rows out of order ({scene} vs {scene_r})")
        same += outcome == outcome_r
        if reach is not None and reach_r is not None:
            worst = max(worst, abs(reach - reach_r))
    return len(runs), same, worst


def distance_m(a, b):
    """Distance of two positions; infinite when a run diverged before 10 s (no position)."""
    if a is None or b is None:
        return math.inf
    return math.hypot(a[0] - b[0], a[1] - b[1])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trike", default=str(ROOT / "build/src/cli/trike"))
    ap.add_argument("--bench", default=str(ROOT / "build/tests/bench/trike_bench_bullet"))
    ap.add_argument("--out", default=str(ROOT / "build/bullet_solver_study"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--max-candidates", type=int, default=3,
                    help="cheapest candidates run on the whole thesis set (each costs a batch)")
    ap.add_argument("--cheaper-on-thesis-set", type=int, default=1,
                    help="settings cheaper than the default (the most accurate first) run on the thesis set")
    ap.add_argument("--write", action="store_true", help="splice the table into README.md")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cases = list(OPEN_LOOP) + FIGURES
    settings = [REFERENCE, REFERENCE_CHECK] + list(STEP_REFERENCES.values()) + GRID

    # 1. Position after 10 s, every setting, every case.
    short = run_all(args.trike, out, args.jobs, [(c, s, False) for s in settings for c in cases])
    error_m = {s: max(distance_m(short[(c, s, False)]["position_m"], short[(c, REFERENCE, False)]["position_m"])
                      for c in cases) for s in settings}
    per_case_m = {s: {c: distance_m(short[(c, s, False)]["position_m"], short[(c, REFERENCE, False)]["position_m"])
                      for c in cases} for s in settings}
    solver_error_m = {s: max(distance_m(short[(c, s, False)]["position_m"],
                                        short[(c, STEP_REFERENCES[s[3]], False)]["position_m"]) for c in cases)
                      for s in GRID}

    # 2. Whole figure runs for the settings within 1 mm of the reference or of
    # the converged solve at their own step, the default and the references.
    full_settings = [s for s in settings if error_m[s] <= TOLERANCE_POSITION_M or s == DEFAULT
                     or s in (REFERENCE, REFERENCE_CHECK) or s in STEP_REFERENCES.values()
                     or solver_error_m.get(s, math.inf) <= TOLERANCE_POSITION_M]
    full = run_all(args.trike, out, args.jobs, [(c, s, True) for s in full_settings for c in FIGURES])

    def same_ending(s, ref):
        """Same outcome and reach time within 0.1 s as `ref` on both whole figure runs."""
        for c in FIGURES:
            a, r = full[(c, s, True)], full[(c, ref, True)]
            if a["outcome"] != r["outcome"]:
                return False
            if r["reach_time_s"] is not None and abs(a["reach_time_s"] - r["reach_time_s"]) > TOLERANCE_REACH_S:
                return False
        return True

    # The test, against the reference; and the solver's part alone, at
    # the setting's own step against the converged solve there.
    passes_reference = [s for s in GRID if error_m[s] <= TOLERANCE_POSITION_M and same_ending(s, REFERENCE)]
    passes_own_step = [s for s in GRID if solver_error_m[s] <= TOLERANCE_POSITION_M
                       and same_ending(s, STEP_REFERENCES[s[3]])]

    # 3. Cost, one benchmark run.
    context, cost = bench(args.bench, out)
    us_ms = {s: cost[name(s)]["us_per_simulated_ms"] for s in GRID}
    candidates = sorted(passes_reference, key=lambda s: us_ms[s])

    # 4. Every Bullet run of the regression set's thesis set: the reference,
    # the converged solve at the default's step, the default, the cheapest
    # setting that passes at the default's step, the cheaper settings of the
    # grid nearest to the default's accuracy, and the cheapest candidates
    # against the reference until one holds.
    step_ref = STEP_REFERENCES[DEFAULT[3]]
    at_default_step = sorted((s for s in passes_own_step if s[3] == DEFAULT[3]), key=lambda s: us_ms[s])
    cheaper = sorted((s for s in GRID if s[3] == DEFAULT[3] and us_ms[s] < us_ms[DEFAULT]
                      and math.isfinite(solver_error_m[s])), key=lambda s: solver_error_m[s])
    runs = {s: thesis_set(args.trike, out, args.jobs, s) for s in [REFERENCE, step_ref, DEFAULT]
            + at_default_step[:1] + cheaper[:args.cheaper_on_thesis_set]}
    chosen = None
    for s in candidates[:args.max_candidates]:
        runs[s] = thesis_set(args.trike, out, args.jobs, s)
        n, same, worst = thesis_set_agreement(runs[s], runs[REFERENCE])
        if same == n and worst <= TOLERANCE_REACH_S:
            chosen = s
            break

    def ending(c, s):
        if (c, s, True) not in full:
            return "-"
        r = full[(c, s, True)]
        return f"{r['outcome']} {r['reach_time_s']:.2f}" if r["reach_time_s"] is not None else r["outcome"]

    def mm(v):
        return f"{1e3 * v:.3f}" if math.isfinite(v) else "diverged"

    lines = [
        f"Measured by `tools/bullet_solver_study.py` on {context['date'][:10]}: {context['num_cpus']} cores shared "
        f"with other work (load {context.get('load_avg', [float('nan')])[0]:.1f} at the benchmark). Reference: PGS to a "
        f"largest squared correction of {REFERENCE[2]:g} (m/s)^2 (at most {REFERENCE[1]} sweeps) at a "
        f"{REFERENCE[3] * 1e3:g} ms step. Position error: distance from the reference after 10 s on the straight and "
        "turn runs of `tests/bullet_test.cpp` and on Figs. 5.1a and 5.4b (in that order); the solver's share: the "
        "largest of the four distances from the same converged PGS at the setting's own step. Reach times of the "
        "whole figure runs for the settings within 1 mm of either. \"Issue's test\": within 1 mm of the reference "
        "and reach times within 0.1 s of it; \"own step\": the same against the converged solve at the setting's "
        "step. CPU of the bare step of the bench scene (`BM_BulletSolverStep`), one `trike_bench_bullet` run, beside "
        f"MuJoCo's step of the exported MJCF at 1 ms (`BM_MujocoStep`): "
        f"{cost['BM_MujocoStep']['us_per_physics_step']:.1f} us, and the default's `BM_BulletBareStep`: "
        f"{cost['BM_BulletBareStep']['us_per_physics_step']:.1f} us.",
        "",
        "| solver | sweeps | threshold (m/s)^2 | step (ms) | CPU us / step | CPU us / simulated ms "
        "| position error (mm): straight / turn / 5.1a / 5.4b | solver's share (mm) "
        "| Fig. 5.1a reach (s) | Fig. 5.4b reach (s) | issue's test | own step |",
        "|---|---:|---:|---:|---:|---:|---|---:|---|---|---|---|",
    ]
    for s in [REFERENCE, REFERENCE_CHECK] + list(STEP_REFERENCES.values()) + GRID:
        c = cost.get(name(s))
        label = f"{s[0]}{' (the default)' if s == DEFAULT else ''}{' **chosen**' if s == chosen else ''}"
        if s == REFERENCE:
            verdicts = "reference | -"
        elif s in GRID:
            verdicts = f"{'yes' if s in passes_reference else 'no'} | {'yes' if s in passes_own_step else 'no'}"
        else:
            verdicts = "- | -"
        cpu = f"{c['us_per_physics_step']:.1f} | {c['us_per_simulated_ms']:.1f}" if c else "- | -"
        share = mm(solver_error_m[s]) if s in solver_error_m else "-"
        lines.append(f"| {label} | {s[1]} | {s[2]:g} | {s[3] * 1e3:g} | {cpu} | "
                     f"{' / '.join(mm(per_case_m[s][k]) for k in cases)} | {share} | {ending('fig5_1a', s)} | "
                     f"{ending('fig5_4b', s)} | {verdicts} |")
    fallbacks = {s: cost[name(s)].get("mlcp_fallbacks_per_step", 0.0) for s in GRID if s[0] != "pgs"}
    lines += ["", "MLCP steps on which Bullet fell back to PGS in the benchmark: " +
              ", ".join(f"{name(s)} {100 * f:.2g} %" for s, f in fallbacks.items()) +
              " (Lemke's runs diverge: its benchmark figures are not of a working solve)."]
    n_runs = len(runs[REFERENCE])
    lines += ["", f"Every Bullet run of the regression set's `thesis.set` ({n_runs} runs: the nine figures, Fig. 5.1b "
              "from 8 headings, 4 random fields around Fig. 5.4b):", "",
              f"| setting | CPU us / simulated ms | same outcome as the reference | largest reach-time difference "
              f"(s) | same outcome as {name(step_ref)} | largest reach-time difference (s) |",
              "|---|---:|---:|---:|---:|---:|"]
    for s, r in runs.items():
        n, same, worst = thesis_set_agreement(r, runs[REFERENCE])
        n2, same2, worst2 = thesis_set_agreement(r, runs[step_ref])
        cpu = f"{us_ms[s]:.1f}" if s in us_ms else "-"
        lines.append(f"| {name(s)}{' (the default)' if s == DEFAULT else ''} | {cpu} | {same} / {n} | {worst:.2f} "
                     f"| {same2} / {n2} | {worst2:.2f} |")
    table = "\n".join(lines) + "\n"
    summary = {"chosen": name(chosen) if chosen else None, "default": name(DEFAULT),
               "passes_reference": [name(s) for s in passes_reference],
               "passes_own_step": [name(s) for s in passes_own_step],
               "thesis_set": {name(s): {"vs_reference": thesis_set_agreement(r, runs[REFERENCE]),
                                        "vs_converged_default_step": thesis_set_agreement(r, runs[step_ref])}
                              for s, r in runs.items()},
               "us_per_simulated_ms": {name(s): us_ms[s] for s in GRID},
               "position_error_m": {name(s): per_case_m[s] for s in settings},
               "solver_error_m": {name(s): solver_error_m[s] for s in GRID}}
    (out / "study.json").write_text(json.dumps(summary, indent=1))
    if args.write:
        replace_block(ROOT / "README.md", "bullet-solver", table)
    print(table)
    print(f"chosen: {summary['chosen']} (default {name(DEFAULT)}); pass the issue's test: "
          f"{', '.join(summary['passes_reference']) or 'none'}; pass at their own step: "
          f"{', '.join(summary['passes_own_step']) or 'none'}")


if __name__ == "__main__":
    main()
