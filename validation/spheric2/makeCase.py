#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the SPHERIC Test 2 case (Kleefsman et al. 2005 dam break with a box) at a spacing.

mpsParticleGen puts every wall face on a lattice plane x = i l0 (origin 0), so the geometry of
validation-data/README.md section 3 is snapped to the nearest plane; the snapped values and
their offsets from the experiment are printed and written to <case>/geometry.md. Pressure
sensors sit on the snapped box faces (at the experimental position along the face), height
gauges at their experimental (x, y), feet on the floor.

Examples:
    makeCase.py                          # the committed coarse case, l0 = 0.025 m, in ./case
    makeCase.py --spacing 0.0125 --case run/spheric2-fine --end-time 6
"""
from __future__ import annotations

import argparse
import csv
import shutil
from pathlib import Path

HERE = Path(__file__).resolve().parent
DATA = HERE.parents[0] / "validation-data" / "spheric_test2_probe_positions.csv"

TANK = (3.22, 1.0, 1.0)
WATER_X = (1.992, 3.22)
WATER_HEIGHT = 0.55
BOX_MIN = (0.6635, 0.2985, 0.0)
BOX_MAX = (0.8245, 0.7015, 0.161)


def snap(value: float, l0: float) -> float:
    return round(round(value / l0) * l0, 10)


def vector(values) -> str:
    return "[" + ", ".join(f"{v:.10g}" for v in values) + "]"


def probes() -> list[dict[str, str]]:
    with DATA.open(newline="") as stream:
        return list(csv.DictReader(stream))


def particle_gen_dict(l0: float) -> tuple[str, list[tuple[str, float, float]]]:
    tank = [snap(v, l0) for v in TANK]
    water = [snap(WATER_X[0], l0), tank[0]]
    height = snap(WATER_HEIGHT, l0)
    box_min = [snap(v, l0) for v in BOX_MIN]
    box_max = [snap(v, l0) for v in BOX_MAX]
    offsets = [
        ("tank length x", TANK[0], tank[0]), ("tank width y", TANK[1], tank[1]),
        ("door x (water starts)", WATER_X[0], water[0]), ("water height", WATER_HEIGHT, height),
        ("box x min", BOX_MIN[0], box_min[0]), ("box x max (face to the water)", BOX_MAX[0],
                                                  box_max[0]),
        ("box y min", BOX_MIN[1], box_min[1]), ("box y max", BOX_MAX[1], box_max[1]),
        ("box height", BOX_MAX[2], box_max[2]),
    ]
    text = f"""# SPHERIC Test 2 (Kleefsman et al. 2005), written by makeCase.py --spacing {l0:g}:
# every face snapped to the lattice (geometry.md lists the offsets from the experiment).
# Frame of validation-data/README.md section 3: x from the wall opposite the reservoir, z up.
dimension: 3
spacing: {l0:.10g}
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: {vector(tank)}
    solid: outside
    layers: 3            # one wall layer and two dummy layers
    open: [zMax]
  - name: box
    type: box
    min: {vector(box_min)}
    max: {vector(box_max)}
    solid: inside
fluid:
  - name: reservoir      # behind the door at x = {water[0]:g}, removed at t = 0
    type: box
    min: [{water[0]:.10g}, 0, 0]
    max: [{water[1]:.10g}, {tank[1]:.10g}, {height:.10g}]
"""
    return text, offsets, box_min, box_max


def sample_dict(box_min: list[float], box_max: list[float], l0: float) -> str:
    gauges, faces, tops = [], [], []
    for row in probes():
        x, y = float(row["x_m"]), float(row["y_m"])
        if row["name"].startswith("H"):
            gauges.append(f"            {row['name']}: [{x:.10g}, {y:.10g}, 0]")
        elif "face" in row["kind"]:
            faces.append(f"            {row['name']}: [{box_max[0]:.10g}, {y:.10g}, "
                         f"{float(row['z_m']):.10g}]")
        else:
            along = BOX_MAX[0] - x  # distance from the front edge, kept on the snapped box
            tops.append(f"            {row['name']}: [{box_max[0] - along:.10g}, {y:.10g}, "
                        f"{box_max[2]:.10g}]")
    grow = l0  # the group box takes in the wall layer on every face of the obstacle
    lines = [
        "# Probes of SPHERIC Test 2: postProcessing/<set>/<startTime>/<set>.csv.",
        "# Every key: libmps/sampling/*.cpp headers.",
        "sets:",
        "    waterHeight:            # H1-H4: vertical wave gauges, feet on the floor",
        "        type: waterHeight",
        "        up: [0, 0, 1]",
        "        gauges:",
        *gauges,
        "    pressure:               # P1-P4 on the face towards the water, P5-P8 on the top",
        "        type: pressure",
        "        radius: 2.1",
        "        points:",
        *faces,
        *tops,
        "    pressureFiltered:       # the same, low-passed over 5 ms (the sensors' scale)",
        "        type: pressure",
        "        timeFilter: 0.005",
        "        points:",
        *faces,
        *tops,
        "    force:                  # pressure force on the obstacle",
        "        type: force",
        "        groups:",
        "            box:",
        f"                min: {vector([box_min[0] - grow, box_min[1] - grow, l0 / 2])}",
        f"                max: {vector([box_max[0] + grow, box_max[1] + grow, box_max[2] + grow])}",
        "    energy:",
        "        type: energy",
    ]
    return "\n".join(lines) + "\n"


def control_dict(end_time: float, write_interval: float) -> str:
    return f"""# mpsFoam run control. Every key: etc/caseDicts/annotated/controlDict
application: mpsFoam
startFrom: startTime
startTime: 0
endTime: {end_time:g}               # s; the benchmark asks for 6
deltaT: 2.0e-3            # s; the largest step (maxCo sets it)
maxCo: 0.2
writeInterval: {write_interval:g}       # s of simulated time between particles.vtu writes
sampleEvery: 1            # in-run probes at every step
progressInterval: 10
"""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spacing", type=float, default=0.025, help="l0 in m (default 0.025)")
    parser.add_argument("--case", type=Path, default=HERE / "case", help="case folder to write")
    parser.add_argument("--end-time", type=float, default=6.0,
                        help="endTime in s (default 6, the benchmark)")
    parser.add_argument("--write-interval", type=float, default=0.1)
    arguments = parser.parse_args()
    l0, case = arguments.spacing, arguments.case
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(parents=True, exist_ok=True)
    text, offsets, box_min, box_max = particle_gen_dict(l0)
    (case / "system" / "particleGenDict").write_text(text)
    (case / "system" / "sampleDict").write_text(sample_dict(box_min, box_max, l0))
    (case / "system" / "controlDict").write_text(
        control_dict(arguments.end_time, arguments.write_interval))
    for name in ("mpsSchemes", "mpsSolution"):
        shutil.copyfile(HERE / "templates" / name, case / "system" / name)
    for name in ("g", "transportProperties"):
        shutil.copyfile(HERE / "templates" / name, case / "constant" / name)
    if case.resolve() != (HERE / "case").resolve():
        shutil.copyfile(HERE / "case" / "Allrun", case / "Allrun")
        (case / "Allrun").chmod(0o755)
    table = ["| quantity | experiment (m) | case (m) | offset (m) |", "|---|---|---|---|"]
    table += [f"| {name} | {exp:g} | {got:g} | {got - exp:+.4f} |" for name, exp, got in offsets]
    (case / "geometry.md").write_text(
        f"# Snapped geometry at l0 = {l0:g} m (makeCase.py)\n\n" + "\n".join(table) + "\n")
    print("\n".join(table))
    print(f"Wrote {case}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
