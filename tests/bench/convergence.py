#!/usr/bin/env python3
"""The convergence study of docs/physics.md.

Simulates the examples and the evolved robots of tests/bench/robots/ (one folder a group)
under variants of the [simulation] settings and prints, per group and variant, how far each
robot's distance is from its reference (the same settings at a quarter of the step), the
deepest sink into the ground, the farthest a hinge went past its stop, and the simulation
speed (processor time, so only roughly comparable on a shared machine). Every number comes
from build/tests/bench_physics (tests/bench/physics_study.cpp).

  tests/bench/convergence.py [--group NAME]... [--robots DIR]... [--per-robot]
                             [--table dt,iterations,seed,contacts|all] [--set KEY=VALUE]... [--repeat N]

--set changes the base settings every variant starts from (the defaults otherwise).
"""

import argparse
import glob
import math
import os
import statistics
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_DT = 0.005  # s, the default of src/sim/settings.h
PROBE = os.environ.get("BENCH_PHYSICS", os.path.join(TOP, "build", "tests", "bench_physics"))


def run(robots, sets, extra=(), repeat=1):
    """One bench_physics run: {robot: (distance, sink_mm, excess_deg, steps, wall, stop)}."""
    cmd = [PROBE, "--repeat", str(repeat)]
    for s in sets:
        cmd += ["--set", s]
    cmd += list(extra) + robots
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = {}
    for line, path in zip(out.splitlines(), robots):
        f = line.split("\t")
        rows[path] = (float(f[1]), float(f[2]), float(f[3]), int(f[4]), float(f[5]), f[8])
    return rows


def name(path):
    return os.path.splitext(os.path.basename(path))[0]


def summary(label, rows, ref, robots, per_robot):
    """One table row: the variant against the reference distances."""
    errors = []
    for r in robots:
        d, dref = rows[r][0], ref[r][0]
        errors.append(abs(d - dref) / max(dref, 0.05))
    steps = sum(rows[r][3] for r in robots)
    wall = sum(rows[r][4] for r in robots)
    sink = max(rows[r][1] for r in robots)
    excess = max(rows[r][2] for r in robots)
    failed = sum(1 for r in robots if rows[r][5] != "completed")
    within = sum(1 for e in errors if e < 0.1)
    print(f"| {label} | {100 * statistics.median(errors):.1f} % | {100 * max(errors):.0f} % | "
          f"{within}/{len(robots)} | {sink:.2f} | {excess:.2f} | {steps / wall:,.0f} | {failed} |")
    if per_robot:
        print("|   | " + " ".join(f"{name(r)} {rows[r][0]:.3f}" for r in robots) + " | | | | | | |")


def header(title, what):
    print(f"\n### {title}\n")
    print(f"| {what} | median error | worst error | within 10 % | max sink (mm) | max past stop (deg) "
          f"| steps/s | stopped |")
    print("|---|---|---|---|---|---|---|---|")


GROUPS = {
    "examples": "the hand-made robots of examples/",
    "earlier": "hall of fame of examples/demo.toml seeds 1 and 2, evolved under the earlier defaults",
    "new_one": "hall of fame of seed 1 evolved under the new defaults, one evaluation per robot",
    "new_robust": "hall of fame of seed 1 evolved under the new defaults, the worst of two evaluations",
    "defaults": "halls of fame of examples/demo.toml seeds 1-3 and examples/paper.toml seeds 4, 5 and 7, "
                "evolved at the current defaults (docs/physics.md section 7)",
}


def study(title, robots, base, tables, a):
    dt = DEFAULT_DT
    for s in base:
        if s.startswith("dt="):
            dt = float(s[3:])
    print(f"\n## {title}\n")
    print(f"robots: {len(robots)}; base settings: {' '.join(base) or 'defaults'}; "
          "error = |d - d_ref| / max(d_ref, 0.05 m), d_ref at dt/4")
    ref = run(robots, base + [f"dt={dt / 4}"])

    def variant(label, sets, extra=(), against=None):
        summary(label, run(robots, base + sets, extra, a.repeat), against or ref, robots, a.per_robot)

    if "dt" in tables:
        header("Step", "dt (s)")
        for f in (2, 1, 0.5):
            variant(f"{dt * f:g}", [f"dt={dt * f}"])
        variant(f"{dt:g}, exact solver", [], ["--exact"])
        variant(f"{dt / 4:g}, exact solver", [f"dt={dt / 4}"], ["--exact"])
    if "iterations" in tables:
        header("QuickStep iterations", "iterations")
        for it in (10, 20, 40, 80, 200):
            variant(str(it), [f"solver_iterations={it}"])
    if "seed" in tables:
        header("ODE's random seed (QuickStep's constraint order), heading and friction", "condition")
        for seed in (0, 1, 2, 3):
            variant(f"seed {seed}", [], ["--seed", str(seed)])
        variant("heading 45 deg", [], ["--heading", "45"])
        variant("heading 90 deg", [], ["--heading", "90"])
        variant("friction x0.9", [], ["--friction-scale", "0.9"])
        variant("friction x1.1", [], ["--friction-scale", "1.1"])
    if "contacts" in tables:
        nominal = run(robots, base)
        print("\nerror here = |d - d_nominal| / max(d_nominal, 0.05 m): what the setting changes")
        header("Contacts and stops", "setting")
        for sets in (["contact_erp=0.2"], ["contact_erp=0.8"], ["contact_cfm=1e-7"], ["contact_cfm=1e-4"],
                     ["contact_layer=0"], ["contact_layer=0.0005"], ["stop_erp=0.2"], ["stop_cfm=1e-6"],
                     ["self_friction=0"], ["self_friction=1"]):
            variant(" ".join(sets), sets, against=nominal)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--group", action="append", default=[],
                    help="examples, or a folder under tests/bench/robots (repeatable; all by default)")
    ap.add_argument("--robots", action="append", default=[], help="another folder of .adam files (repeatable)")
    ap.add_argument("--table", default="all")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE of the base settings")
    ap.add_argument("--repeat", type=int, default=1, help="runs per timing (the fastest counts)")
    ap.add_argument("--per-robot", action="store_true", help="also print every robot's distance")
    a = ap.parse_args()
    tables = ["dt", "iterations", "seed", "contacts"] if a.table == "all" else a.table.split(",")
    groups = a.group or ([] if a.robots else list(GROUPS))
    for g in groups:
        if g == "examples":
            robots = sorted(glob.glob(os.path.join(TOP, "examples", "*.adam")))
        else:
            robots = sorted(glob.glob(os.path.join(TOP, "tests", "bench", "robots", g, "*.adam")))
        study(f"{g}: {GROUPS.get(g, g)}", robots, list(a.set), tables, a)
    for folder in a.robots:
        study(folder, sorted(glob.glob(os.path.join(folder, "*.adam"))), list(a.set), tables, a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
