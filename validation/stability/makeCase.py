#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes one hard case of the stability study (README.md) as a case folder, at a spacing and
with a named scheme set.

Cases (SPEC section 4 and issue 7):
    stillTank          3D tank at rest, 0.1 x 0.1 m, water 0.15 m deep, 10 s
    sloshing           2D tank L = 0.4 m, depth h = 0.2 m, surface a cos(pi x / L), a = 0.01 m
    wetBed             2D dam break, column 0.4 x 0.3 m into a 0.03 m layer, tank 1.6 m
    damBreak           tutorials/damBreak to the paper's 2.8 s
    damBreakObstacle   tutorials/damBreakObstacle (to its 0.5 s)
    damBreak3D         tutorials/damBreak3D (to its 0.4 s)
Every case gets the probes of the study: energy, numberDensityError, wallPenetration, a
pressure probe on the floor (`bottom`) and, for sloshing, two wave gauges at the end walls.
The schemes are the damBreak tutorial's mpsSchemes with the set's keys changed
(schemeSets.SCHEMES).

Examples:
    makeCase.py sloshing --case run/sloshing                 # default spacing, tutorial schemes
    makeCase.py sloshing --fine --schemes HS --case run/sloshing-HS-fine
    makeCase.py --list
"""
from __future__ import annotations

import argparse
import math
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "validation" / "damBreak"))

import damBreakRun  # noqa: E402  (set_key: edits YAML keys, keeping comments)
from schemeSets import SCHEMES, apply_schemes  # noqa: E402,F401  (SCHEMES: makeCase.SCHEMES)

L = 0.146  # the paper's column width
G = 9.8

def fmt(value) -> str:
    return "[" + ", ".join(f"{v:.10g}" for v in value) + "]"


# --- the generated cases ------------------------------------------------------------------

def still_tank(l0: float) -> dict:
    gen = f"""# Still tank (validation/stability): water 0.15 m deep in a 0.1 x 0.1 m tank, at rest.
dimension: 3
spacing: {l0:.10g}
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.2]
    solid: outside
    layers: 3
    open: [zMax]
fluid:
  - name: water
    type: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.15]
"""
    return {"particleGenDict": gen, "g": [0, 0, -G], "endTime": 10.0, "writeInterval": 1.0,
            "bottom": [0.05, 0.05, 0.0], "gauges": None}


def sloshing(l0: float, length=0.4, depth=0.2, amplitude=0.01) -> dict:
    """2D, y up: the lattice columns x = i l0 with their top at depth + a cos(pi x / L) snapped
    to the lattice (a lattice fluid can only hold its surface to within l0), one box per run of
    columns with the same top. A box's faces must lie on lattice planes and have some width, so a
    run of one column reaches back over the previous (higher) column, which holds its points
    already."""
    columns = []
    n = round(length / l0)
    tops = [round((depth + amplitude * math.cos(math.pi * i * l0 / length)) / l0) for i in range(n)]
    first = 1
    for i in range(1, n):
        if i + 1 < n and tops[i + 1] == tops[i]:
            continue
        start = first if i > first else first - 1
        columns.append(f"""  - name: columns{first}to{i}
    type: box
    min: [{start * l0:.10g}, 0]
    max: [{i * l0:.10g}, {tops[i] * l0:.10g}]""")
        first = i + 1
    gen = f"""# Sloshing tank (validation/stability): 2D, L = {length:g} m, depth {depth:g} m, free
# surface {depth:g} + {amplitude:g} cos(pi x / L) (the first mode), snapped to the lattice.
dimension: 2
spacing: {l0:.10g}
walls:
  - name: tank
    type: box
    min: [0, 0]
    max: [{length:.10g}, {2 * depth:.10g}]
    solid: outside
    layers: 3
    open: [yMax]
fluid:
""" + "\n".join(columns) + "\n"
    return {"particleGenDict": gen, "g": [0, -G, 0], "endTime": 5.0, "writeInterval": 0.5,
            "bottom": [length / 2, 0, 0],
            "gauges": {"left": [2 * l0, 0, 0], "right": [length - 2 * l0, 0, 0]},
            "up": [0, 1, 0], "sloshing": {"length": length, "depth": depth,
                                          "amplitude": amplitude}}


def wet_bed(l0: float, length=1.6, column=(0.4, 0.3), layer=0.03) -> dict:
    gen = f"""# Wet-bed dam break (validation/stability): 2D, a {column[0]:g} x {column[1]:g} m
# column at the back wall falls into a {layer:g} m layer (d/h0 = {layer / column[1]:.2g}, as
# Janosi et al. 2004) along a {length:g} m tank.
dimension: 2
spacing: {l0:.10g}
walls:
  - name: tank
    type: box
    min: [0, 0]
    max: [{length:.10g}, 0.6]
    solid: outside
    layers: 3
    open: [yMax]
fluid:
  - name: column
    type: box
    min: [0, 0]
    max: [{column[0]:.10g}, {column[1]:.10g}]
  - name: layer
    type: box
    min: [{column[0]:.10g}, 0]
    max: [{length:.10g}, {layer:.10g}]
"""
    # maxCo 0.1, not the tutorials' 0.2 (README "The fine wet bed's blow-up"): at 0.2 clusters
    # of close pairs in the surge run away within 5 steps (0.0025 m: stopped at 0.38 s; 0.005 m:
    # stopped at 0.876 s with writes every 0.01 s); the paper's Courant number is below 0.05.
    return {"particleGenDict": gen, "g": [0, -G, 0], "endTime": 1.5, "writeInterval": 0.1,
            "maxCo": 0.1, "bottom": [column[0] + 0.2, 0, 0],
            "gauges": {"H1": [column[0] + 0.2, 0, 0], "H2": [column[0] + 0.6, 0, 0]},
            "up": [0, 1, 0]}


#: name -> (tutorial or None, default spacing, finer spacing, end time or None = the tutorial's)
CASES = {
    "stillTank": (None, 0.01, 0.005, still_tank),
    "sloshing": (None, 0.005, 0.0025, sloshing),
    "wetBed": (None, 0.005, 0.0025, wet_bed),
    "damBreak": ("damBreak", L / 10, L / 15, None),
    "damBreakObstacle": ("damBreakObstacle", 0.012, 0.008, None),
    "damBreak3D": ("damBreak3D", L / 10, L / 15, None),
}
TUTORIAL_END = {"damBreak": 2.8, "damBreakObstacle": 0.5, "damBreak3D": 0.4}
TUTORIAL_BOTTOM = {"damBreak": [L / 2, L / 2, 0], "damBreakObstacle": [0.072, 0.072, 0],
                   "damBreak3D": [L / 2, L / 2, 0]}


def sample_dict(spec: dict) -> str:
    lines = ["# Probes of the stability study (validation/stability/README.md).", "sets:",
             "    energy:", "        type: energy",
             "    numberDensityError:", "        type: numberDensityError",
             "    wallPenetration:", "        type: wallPenetration",
             "    bottom:                 # the floor pressure probe", "        type: pressure",
             "        points:", f"            bottom: {fmt(spec['bottom'])}"]
    if spec.get("gauges"):
        lines += ["    waterHeight:", "        type: waterHeight", f"        up: {fmt(spec['up'])}",
                  "        gauges:"]
        lines += [f"            {k}: {fmt(v)}" for k, v in spec["gauges"].items()]
    return "\n".join(lines) + "\n"


def named_spacing(case_name: str, fine: bool, spacing: float | None) -> tuple[bool, float | None]:
    """(fine, spacing), a --spacing that is the case's default or finer one read as that one:
    the run then has one folder and one row name however its spacing was given, and the
    generated cases the finer spacing's step (5e-4 s) with it."""
    _, coarse, finer, _ = CASES[case_name]
    if spacing is not None and math.isclose(spacing, finer, rel_tol=1e-6):
        return True, None
    if spacing is not None and math.isclose(spacing, coarse, rel_tol=1e-6):
        return False, None
    return fine, spacing


def make(case_name: str, case: Path, fine: bool = False, scheme: str = "tutorial",
         end_time: float | None = None, spacing: float | None = None,
         write_interval: float | None = None) -> Path:
    """spacing: any l0 instead of the default or --fine one; write_interval: particles.vtu
    every so many s instead of the case's (stabilityMatrix's lost-particle split wants them
    often)."""
    tutorial, coarse, finer, builder = CASES[case_name]
    fine, spacing = named_spacing(case_name, fine, spacing)
    l0 = spacing or (finer if fine else coarse)
    case = Path(case)
    if case.exists():
        shutil.rmtree(case)
    source = ROOT / "tutorials" / (tutorial or "damBreak")
    for folder in ("system", "constant"):
        shutil.copytree(source / folder, case / folder)
    system = case / "system"
    if tutorial:
        spec = {"bottom": TUTORIAL_BOTTOM[case_name], "gauges": None}
        damBreakRun.set_key(system / "particleGenDict", "spacing", l0)
        end = end_time or TUTORIAL_END[case_name]
        write = 0.1
    else:
        spec = builder(l0)
        (system / "particleGenDict").write_text(spec["particleGenDict"])
        (case / "constant" / "g").write_text(f"g: {fmt(spec['g'])}   # m/s^2\n")
        end = end_time or spec["endTime"]
        write = spec["writeInterval"]
        # The largest step these cases were measured with (the damBreak tutorial, whose
        # controlDict they start from, caps its step at 2e-4 s for its surge front since
        # 2026-12-15): 1e-3 s, 5e-4 s at the finer spacing.
        damBreakRun.set_key(system / "controlDict", "deltaT",
                            5e-4 if fine and case_name != "stillTank" else 1e-3)
        if "maxCo" in spec:
            damBreakRun.set_key(system / "controlDict", "maxCo", spec["maxCo"])
        # ... and the PPE tolerance they were measured with (the tutorial's is 1e-6 since then).
        damBreakRun.set_key(system / "mpsSolution", "pressure.tolerance", 1e-8)
    damBreakRun.set_key(system / "controlDict", "endTime", end)
    damBreakRun.set_key(system / "controlDict", "writeInterval", min(write_interval or write, end))
    # Which stage raised the energy (libmps/scheme/energyBudget.hpp): a few passes over the
    # particles a step, read back by measureRun.measure.
    damBreakRun.set_key(system / "controlDict", "energyBudget", "on")
    (system / "sampleDict").write_text(sample_dict(spec))
    apply_schemes(system / "mpsSchemes", scheme)
    (case / "case.txt").write_text(f"case {case_name}\nspacing {l0:.10g}\nscheme {scheme}\n"
                                   f"endTime {end:g}\n" + (f"sloshing {spec['sloshing']}\n"
                                                           if "sloshing" in spec else ""))
    return case


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("name", nargs="?", choices=list(CASES))
    parser.add_argument("--case", type=Path, help="the folder to write (replaced)")
    parser.add_argument("--fine", action="store_true", help="the finer spacing")
    parser.add_argument("--spacing", type=float, help="any other spacing, m")
    parser.add_argument("--schemes", default="tutorial", choices=list(SCHEMES))
    parser.add_argument("--end-time", type=float)
    parser.add_argument("--write-interval", type=float, help="s between particles.vtu writes")
    parser.add_argument("--list", action="store_true", help="list cases and scheme sets")
    args = parser.parse_args(argv)
    if args.list or not args.name:
        for name, (tutorial, coarse, finer, _) in CASES.items():
            print(f"{name:18s} l0 {coarse:.4g} m (fine {finer:.4g})"
                  + (f", tutorials/{tutorial}" if tutorial else ""))
        for name, (what, _) in SCHEMES.items():
            print(f"  schemes {name:13s} {what}")
        return 0
    case = make(args.name, args.case or Path(args.name), args.fine, args.schemes, args.end_time,
                args.spacing, args.write_interval)
    print(case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
