#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Surge front and column height of a dam-break case against the experiments.

Reads the in-run probes of mpsFoam,
    <case>/postProcessing/surgeFront/0/surgeFront.csv      time,surgeFront   (s, m)
    <case>/postProcessing/columnHeight/0/columnHeight.csv  time,columnHeight (s, m)
and draws, as Zhang & Wan (2011) Figs. 10 and 11, Z/L against t sqrt(2g/L) with Martin & Moyce
(1952) and Koshizuka & Oka (1996), and H/(2L) against t sqrt(g/L) with Martin & Moyce. Prints
the simulated values at the experimental times with the relative error, its RMS, and the
front arrival times.

Examples:
    plotSurgeFront.py --case tutorials/damBreak
    plotSurgeFront.py --case run/damBreak --L 0.146 --output damBreak.png
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as missing:
    sys.exit(
        f"plotSurgeFront.py: error: Python package '{missing.name}' is missing; run "
        "etc/install-dependencies and use $MPS_PYTHON (set by etc/bashrc)"
    )

import atomicWrite
import damBreakData as dbd

ARRIVAL_LEVELS = (2.0, 3.0)  # Z/L at which the front arrival time T is reported


def parse_arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description="Plot the surge front Z/L and column height H/(2L) of a dam-break case "
        "against Martin & Moyce (1952) and Koshizuka & Oka (1996).",
    )
    parser.add_argument("--case", required=True, type=Path, help="the case folder")
    parser.add_argument("--L", type=float, default=dbd.L_DEFAULT,
                        help="initial column width L in m (default %(default)s)")
    parser.add_argument("--front-limit", type=float, default=4.0,
                        help="Z/L of the tank's end wall: experimental points beyond it are "
                        "not compared (default %(default)s, the damBreak tank of 4L)")
    parser.add_argument("--output", type=Path, default=None,
                        help="the PNG to write (default <case>/surgeFront.png)")
    arguments = parser.parse_args(argv)
    if not arguments.L > 0.0:
        parser.error(f"--L must be positive, got {arguments.L}")
    return arguments


def print_comparison(title: str, time: str, quantity: str, comparisons: list[dbd.Comparison],
                     simulation: dbd.Series, excluded: str) -> None:
    print(f"\n{title}; the run covers {simulation.x[0]:.3g} to {simulation.x[-1]:.3g}")
    for comparison in comparisons:
        print(f"  {comparison.label}")
        if comparison.compared():
            exp, mps = f"{quantity} exp", f"{quantity} mps"
            print(f"    {time:>7} {exp:>11} {mps:>11} {'rel. error':>11}")
        outside = excluded_count = 0
        for x, e, s, r in zip(comparison.x, comparison.experiment, comparison.simulation,
                              comparison.relative_error):
            if math.isfinite(r):
                print(f"    {x:7.3f} {e:11.3f} {s:11.3f} {100.0 * r:+10.1f}%")
            elif math.isfinite(s):
                excluded_count += 1
            else:
                outside += 1
        rms = comparison.rms_relative_error()
        rms_text = f"{100.0 * rms:.1f} %" if math.isfinite(rms) else "-"
        notes = [f"{outside} outside the run"] if outside else []
        notes += [f"{excluded_count} {excluded}"] if excluded_count else []
        print(f"    RMS relative error {rms_text} over {comparison.compared()} of "
              f"{comparison.x.size} points" + (f" ({', '.join(notes)})" if notes else ""))


def print_arrivals(simulation: dbd.Series, experiments: list[dbd.Series]) -> None:
    levels = ", ".join(f"{level:g}" for level in ARRIVAL_LEVELS)
    print(f"\nFront arrival T = t sqrt(2g/L) at Z/L = {levels}")
    for series in [simulation, *experiments]:
        times = ", ".join(
            f"{value:.3f}" if math.isfinite(value := dbd.arrival(series, level)) else "-"
            for level in ARRIVAL_LEVELS
        )
        print(f"  {series.label:<45} {times}")


def plot(front: dbd.Series, height: dbd.Series, front_experiments: list[dbd.Series],
         height_experiments: list[dbd.Series], front_limit: float, title: str,
         output: Path) -> None:
    markers = ["o", "s", "^", "D"]
    figure, (left, right) = plt.subplots(1, 2, figsize=(11.0, 4.5), constrained_layout=True)

    left.plot(front.x, front.y, "-", color="C0", linewidth=1.8, label=front.label)
    for k, experiment in enumerate(front_experiments):
        left.plot(experiment.x, experiment.y, markers[k % len(markers)], color=f"C{k + 1}",
                  markerfacecolor="none", label=experiment.label)
    left.axhline(front_limit, color="0.5", linestyle="--", linewidth=0.8, label="end wall")
    # Up to a little after the front meets the end wall: after that Z/L stays at the wall.
    front_end = max(3.5, float(np.nanmax(front.x)))
    wall_time = dbd.arrival(front, front_limit - 0.01)
    if math.isfinite(wall_time):
        front_end = max(3.5, min(front_end, 1.25 * wall_time))
    left.set_xlim(0.0, front_end)
    left.set_ylim(1.0, front_limit + 0.3)
    left.set_xlabel(r"$t\sqrt{2g/L}$")
    left.set_ylabel(r"$Z/L$")
    left.set_title("Surge front")

    right.plot(height.x, height.y, "-", color="C0", linewidth=1.8, label=height.label)
    for k, experiment in enumerate(height_experiments):
        right.plot(experiment.x, experiment.y, markers[k % len(markers)], color=f"C{k + 1}",
                   markerfacecolor="none", label=experiment.label)
    height_end = max(3.5, float(np.nanmax(height.x)))
    right.set_xlim(0.0, height_end)
    right.set_ylim(0.0, 1.05)
    right.set_xlabel(r"$t\sqrt{g/L}$")
    right.set_ylabel(r"$H/(2L)$")
    right.set_title("Column height at the back wall")

    for axes in (left, right):
        axes.grid(True, linewidth=0.4, alpha=0.6)
        axes.legend(fontsize="small")
    figure.suptitle(title)
    output.parent.mkdir(parents=True, exist_ok=True)
    atomicWrite.save_figure(figure, output, dpi=150)
    plt.close(figure)


def main(argv: list[str] | None = None) -> int:
    arguments = parse_arguments(argv)
    case, L = arguments.case, arguments.L
    output = arguments.output or case / "surgeFront.png"
    try:
        front = dbd.surge_front(case, L)
        height = dbd.column_height(case, L)
        front_experiments = dbd.surge_front_experiments()
        height_experiments = dbd.column_height_experiments()
    except dbd.DataError as error:
        print(f"plotSurgeFront.py: error: {error}", file=sys.stderr)
        return 1

    print(f"Case {case.resolve()}: L = {L:g} m, g = {dbd.G:g} m/s^2")
    print_comparison(
        "Surge front Z/L at the experimental T = t sqrt(2g/L)", "T", "Z/L",
        [dbd.compare(front, e, y_max=arguments.front_limit) for e in front_experiments],
        front, excluded=f"beyond the end wall Z/L = {arguments.front_limit:g}",
    )
    print_comparison(
        "Column height H/(2L) at the experimental tau = t sqrt(g/L)", "tau", "H/2L",
        [dbd.compare(height, e) for e in height_experiments], height, excluded="without a value",
    )
    print_arrivals(front, front_experiments)

    title = f"Dam break, {case.resolve().name}: L = {L:g} m"
    try:
        plot(front, height, front_experiments, height_experiments, arguments.front_limit,
             title, output)
    except OSError as error:
        print(f"plotSurgeFront.py: error: cannot write {output}: {error}", file=sys.stderr)
        return 1
    print(f"\nWrote {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
