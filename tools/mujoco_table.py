#!/usr/bin/env python3
"""The MuJoCo tables: the exported robot (trike export, MJCF) on MuJoCo and
trike's Bullet plant against the exact plant on the open-loop checks of
tests/mujoco/rolling_check.hpp, and the study of MuJoCo's contact settings
behind the export's choice. Runs build/tests/mujoco/trike_mujoco_check.

usage: tools/mujoco_table.py [--check PATH] [--write]

With --write the engine table replaces the text between <!-- mujoco:begin -->
and <!-- mujoco:end --> in README.md, and the contact table the text between
<!-- mujoco-contact:begin --> and <!-- mujoco-contact:end --> in
src/export/README.md; otherwise both are printed.
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys

from readme_block import replace_block

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIOS = [("straight", "straight, 0.5 N m from rest"), ("turn", "turn, δ = 0.2 rad, ideal servo"),
             ("turn_realistic", "turn, δ = 0.2 rad, realistic servo")]
MUJOCO_DEFAULTS = ["timeconst_in_steps=20", "solimp_dmin=0.9", "solimp_dmax=0.95"]
# (label, --contact settings, physics step or None[, wheel shape])
STUDY = [
    ("MuJoCo's defaults: solref (0.02 s, 1), solimp (0.9, 0.95, 0.001)", MUJOCO_DEFAULTS, None),
    ("MuJoCo's defaults, noslip_iterations 10", MUJOCO_DEFAULTS + ["noslip_iterations=10"], None),
    ("MuJoCo's defaults, elliptic cone, impratio 100",
     MUJOCO_DEFAULTS + ["cone=elliptic", "impratio=100"], None),
    ("solref time constant 2 steps (0.002 s)", ["solimp_dmin=0.9", "solimp_dmax=0.95"], None),
    ("**trike's choice**: solref (2 steps, 1), solimp (0.99, 0.99, 0.001)", [], None),
    ("trike's, elliptic cone, impratio 10", ["cone=elliptic", "impratio=10"], None),
    ("trike's, noslip_iterations 10", ["noslip_iterations=10"], None),
    ("trike's, RK4 integrator", ["integrator=RK4"], None),
    ("trike's, physics step 0.5 ms", [], 0.0005),
    ("trike's, physics step 2 ms", [], 0.002),
    ("trike's, cylinder wheel colliders (`wheel_shape = \"cylinder\"`)", [], None, "cylinder"),
]


def run(check, plants, contact=(), step=None, wheel_shape=None):
    args = [check, "--plants", plants]
    if wheel_shape:
        args += ["--wheel-shape", wheel_shape]
    for kv in contact:
        args += ["--contact", kv]
    if step:
        args += ["--physics-step", str(step)]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"mujoco_table: {' '.join(args)} failed:\n{p.stderr}")
    return json.loads(p.stdout)


def sig(v, digits=2):
    """v in plain decimals with `digits` significant digits."""
    if v == 0 or not math.isfinite(v):
        return "0"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(v))))
    return f"{v:.{decimals}f}"


def rel(a, b):
    return f"{sig(100.0 * (a / b - 1.0)):s} %"


def dist_mm(a, b):
    return sig(1e3 * math.hypot(a["x_m"] - b["x_m"], a["y_m"] - b["y_m"]))


def engine_table(data):
    lines = [
        f"MuJoCo {data['mujoco_version']} and Bullet, both at a 1 ms step, against the exact plant after "
        f"{data['duration_s']:g} s; relative differences in %, positions in mm, slips in m/s "
        "(largest wheel, at the end / over the run).",
        "",
        "| open-loop run | exact plant | closed form | speed, MuJoCo / Bullet − exact | turn radius, MuJoCo / Bullet − exact "
        "| position, MuJoCo / Bullet − exact (mm) | lateral slip, MuJoCo | lateral slip, Bullet |",
        "|---|---|---|---:|---:|---:|---|---|",
    ]
    for key, label in SCENARIOS:
        s = data["scenarios"][key]
        e, m, b = (s["plants"][p] for p in ("exact", "mujoco", "bullet"))
        if key == "straight":
            exact = f"v = {e['speed_mps']:.4f} m/s"
            closed = f"v = τ t / (r_w1 M_eff) = {e['speed_closed_form_mps']:.4f} m/s"
            radius = "-"
        else:
            exact = f"R = {e['turn_radius_m']:.4f} m, v = {e['speed_mps']:.4f} m/s"
            closed = f"R = b / tan δ = {s['turn_radius_closed_form_m']:.4f} m"
            radius = f"{rel(m['turn_radius_m'], e['turn_radius_m'])} / {rel(b['turn_radius_m'], e['turn_radius_m'])}"
        lines.append(
            f"| {label} | {exact} | {closed} | {rel(m['speed_mps'], e['speed_mps'])} / {rel(b['speed_mps'], e['speed_mps'])} "
            f"| {radius} | {dist_mm(m, e)} / {dist_mm(b, e)} "
            f"| {m['final_lateral_slip_mps']:.1e} / {m['max_lateral_slip_mps']:.1e} "
            f"| {b['final_lateral_slip_mps']:.1e} / {b['max_lateral_slip_mps']:.1e} |")
    t = data["scenarios"]["turn"]["plants"]
    lines += ["", "After steering to δ at rest (the first 0.2 s of the turns, ideal servo) the exact plant creeps at "
              f"{sig(1e3 * t['exact']['speed_at_second_row_mps'])} mm/s, Bullet at "
              f"{sig(1e3 * t['bullet']['speed_at_second_row_mps'])} mm/s, MuJoCo at "
              f"{sig(1e3 * t['mujoco']['speed_at_second_row_mps'])} mm/s."]
    return "\n".join(lines)


def study_row(label, data):
    st, tu, tr = (data["scenarios"][k]["plants"] for k in ("straight", "turn", "turn_realistic"))
    m = "mujoco" if "mujoco" in st else "bullet"
    sink_um = -1e6 * st[m]["cm_height_change_m"]
    sink = sig(sink_um) if sink_um >= 0.01 else "< 0.01"
    slip_roll = max(data["scenarios"][k]["plants"][m]["max_rolling_slip_mps"] for k in ("straight", "turn", "turn_realistic"))
    return (f"| {label} | {sink} | {rel(st[m]['speed_mps'], st['exact']['speed_mps'])} | {dist_mm(st[m], st['exact'])} "
            f"| {rel(tu[m]['turn_radius_m'], tu['exact']['turn_radius_m'])} | {dist_mm(tu[m], tu['exact'])} "
            f"| {dist_mm(tr[m], tr['exact'])} "
            f"| {tr[m]['final_lateral_slip_mps']:.1e} / {tu[m]['max_lateral_slip_mps']:.1e} | {slip_roll:.1e} |")


def contact_table(check, chosen):
    lines = [
        f"MuJoCo {chosen['mujoco_version']}, each row named by what it changes from MuJoCo's defaults or from "
        f"trike's choice, against the exact plant after {chosen['duration_s']:g} s (1 ms step unless said): the "
        "frame's sink into the ground (its CM's drop over the straight run), speed and position of the straight "
        "run, radius and position of the turns, lateral slip (realistic turn at the end / ideal turn over the "
        "run) and the largest rolling slip (any run).",
        "",
        "| MuJoCo contact settings | sink (µm) | straight: speed − exact | straight: position (mm) "
        "| turn: radius − exact | turn: position (mm) | realistic turn: position (mm) | lateral slip (m/s) "
        "| rolling slip (m/s) |",
        "|---|---:|---:|---:|---:|---:|---:|---|---:|",
    ]
    for label, contact, step, *shape in STUDY:
        wheel_shape = shape[0] if shape else None
        default = not contact and step is None and wheel_shape is None
        data = chosen if default else run(check, "exact,mujoco", contact, step, wheel_shape)
        lines.append(study_row(label, data))
    lines.append(study_row("trike's Bullet plant, for comparison (1 ms, 50 iterations)", chosen_bullet(chosen)))
    return "\n".join(lines)


def chosen_bullet(chosen):
    out = {"scenarios": {}}
    for k, s in chosen["scenarios"].items():
        out["scenarios"][k] = {"plants": {"exact": s["plants"]["exact"], "bullet": s["plants"]["bullet"]}}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", default=str(ROOT / "build" / "tests" / "mujoco" / "trike_mujoco_check"))
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    if not pathlib.Path(args.check).exists():
        sys.exit(f"mujoco_table: {args.check} not found (build with MuJoCo, libmujoco-dev)")
    chosen = run(args.check, "exact,bullet,mujoco")
    engines = engine_table(chosen)
    contact = contact_table(args.check, chosen)
    if args.write:
        replace_block(ROOT / "README.md", "mujoco", engines)
        replace_block(ROOT / "src" / "export" / "README.md", "mujoco-contact", contact)
    else:
        print(engines + "\n\n" + contact)


if __name__ == "__main__":
    main()
