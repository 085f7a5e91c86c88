#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A tank of water at rest: how far the particles wander and whether the floor pressure stays
hydrostatic.

Reads every particles.vtu that <case>/particles.pvd lists and the floor probe
    <case>/postProcessing/bottom/<start>/bottom.csv     time,bottom   (s, Pa)
and prints, for the last write, the largest and the median distance of a fluid particle from
its place at the first write (in units of the spacing l0, from system/particleGenDict; issue 2
asks for at most 0.2 l0 after 1 s), and the floor pressure's mean over the second half of the
run against rho g h (rho from constant/transportProperties, |g| from constant/g, h = --depth).
Draws both against time into <case>/stillTank.png.

Examples:
    plotStillTank.py --case tutorials/stillTank --depth 0.15
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as missing:
    sys.exit(
        f"plotStillTank.py: error: Python package '{missing.name}' is missing; run "
        "etc/install-dependencies and use $MPS_PYTHON (set by etc/bashrc)"
    )

VALIDATION = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(VALIDATION / "damBreak"))
sys.path.insert(0, str(VALIDATION / "sloshing"))
sys.path.insert(0, str(VALIDATION / "stability"))
import atomicWrite  # noqa: E402
import damBreakData as dbd  # noqa: E402  (the probe CSV reader)
import damBreakRun  # noqa: E402  (get_number: a dictionary's value)
from plotSloshing import spacing_of  # noqa: E402
import vtu  # noqa: E402  (the particles.vtu reader)


def hydrostatic_floor_pressure(case: Path, depth: float) -> float:
    """rho |g| h from the case's constant/ dictionaries."""
    try:
        rho = damBreakRun.get_number(case / "constant" / "transportProperties", "rho")
    except (KeyError, ValueError) as error:
        sys.exit(f"plotStillTank.py: error: {error.args[0]}")
    g_path = case / "constant" / "g"
    match = re.search(r"^\s*g:\s*\[([^\]]*)\]", g_path.read_text(), re.MULTILINE)
    if not match:
        sys.exit(f"plotStillTank.py: error: {g_path}: no 'g: [x, y, z]'")
    g = np.array([float(v) for v in match.group(1).split(",")])
    return rho * float(np.linalg.norm(g)) * depth


def written_times(case: Path) -> list[tuple[float, Path]]:
    """(time, particles.vtu) of every write particles.pvd lists, in time order."""
    pvd = case / "particles.pvd"
    if not pvd.is_file():
        sys.exit(f"plotStillTank.py: error: {pvd} not found (run mpsFoam first)")
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read_text())
    return sorted((float(t), case / f) for t, f in entries)


def displacements(case: Path, l0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Time, largest and median distance of the fluid particles from their first places, l0."""
    writes = written_times(case)
    first = vtu.read(writes[0][1])
    fluid = first["type"] == 0
    start = dict(zip(first["id"][fluid], first["position"][fluid]))
    times, largest, median = [], [], []
    for t, path in writes:
        p = vtu.read(path)
        fluid = p["type"] == 0
        origin = np.array([start[i] for i in p["id"][fluid]])
        distance = np.linalg.norm(p["position"][fluid] - origin, axis=1) / l0
        times.append(t)
        largest.append(distance.max())
        median.append(np.median(distance))
    return np.array(times), np.array(largest), np.array(median)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", required=True, type=Path, help="the case folder")
    parser.add_argument("--depth", required=True, type=float,
                        help="water depth h above the floor probe, m")
    parser.add_argument("--output", type=Path, default=None,
                        help="the PNG to write (default <case>/stillTank.png)")
    arguments = parser.parse_args(argv)
    if not arguments.depth > 0:
        parser.error(f"--depth must be positive, got {arguments.depth}")
    case = arguments.case
    l0 = spacing_of(case)
    t, largest, median = displacements(case, l0)
    print(f"Displacement at {t[-1]:g} s: largest {largest[-1]:.3f} l0, median {median[-1]:.3f} "
          f"l0 (l0 = {l0:g} m; issue 2: at most 0.2 l0 after 1 s)")
    expected = hydrostatic_floor_pressure(case, arguments.depth)
    try:
        tp, pressure = dbd.load_probe(case, "bottom", "bottom")
    except dbd.DataError as error:
        sys.exit(f"plotStillTank.py: error: {error} (system/sampleDict needs the pressure set "
                 "`bottom` with the point `bottom` on the floor)")
    later = tp >= tp[0] + 0.5 * (tp[-1] - tp[0])
    mean = float(pressure[later].mean())
    print(f"Floor pressure, mean over {tp[later][0]:g} to {tp[-1]:g} s: {mean:.1f} Pa against "
          f"rho g h = {expected:.1f} Pa ({100 * (mean / expected - 1):+.2f} %)")

    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    top.plot(t, largest, "o-", ms=3, lw=1, label="largest")
    top.plot(t, median, "s-", ms=3, lw=1, label="median")
    top.axhline(0.2, color="k", ls=":", lw=1, label="0.2 l0 (issue 2, at 1 s)")
    top.set_ylabel("distance from start (l0)")
    top.legend(loc="upper left", fontsize=8)
    top.set_title(f"Still tank, l0 = {l0:g} m")
    # From the first solve on: at t = 0 the pressure is not yet solved for (0 Pa).
    solved = tp > tp[0]
    bottom.plot(tp[solved], pressure[solved] - expected, lw=1, label="floor probe")
    bottom.axhline(0.0, color="k", ls=":", lw=1)
    bottom.set_xlabel("t (s)")
    bottom.set_ylabel(f"pressure - rho g h (Pa)\n(rho g h = {expected:.0f} Pa)")
    bottom.legend(loc="upper right", fontsize=8)
    atomicWrite.write_plot(figure, arguments.output or case / "stillTank.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
