#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The first sloshing mode of a case against linear theory.

Reads the water-height gauges mpsFoam samples at the two end walls,
    <case>/postProcessing/waterHeight/<start>/waterHeight.csv   time,left,right   (s, m)
fits a damped cosine to left - right (which cancels the even modes), and prints its period
against the linear theory of the first mode (sloshingPeriod.py) and its decay rate. Draws the
gauge difference, the fit and the undamped linear-theory cosine through the first half period
into <case>/sloshing.png. A run shorter than one theoretical period is plotted but not fitted.

Examples:
    plotSloshing.py --case tutorials/sloshing
    plotSloshing.py --case run/sloshing --length 0.4 --depth 0.2 --output sloshing.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as missing:
    sys.exit(
        f"plotSloshing.py: error: Python package '{missing.name}' is missing; run "
        "etc/install-dependencies and use $MPS_PYTHON (set by etc/bashrc)"
    )

import sloshingPeriod

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "damBreak"))
import atomicWrite  # noqa: E402
import damBreakData as dbd  # noqa: E402  (the probe CSV reader)
import damBreakRun  # noqa: E402  (get_number: a dictionary's value)


def parse_arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description="Fit the first sloshing mode of a case and compare its period with linear "
        "theory.")
    parser.add_argument("--case", required=True, type=Path, help="the case folder")
    parser.add_argument("--length", type=float, default=0.4,
                        help="tank length between the first wall layers, m (default %(default)s)")
    parser.add_argument("--depth", type=float, default=0.2,
                        help="mean water depth, m (default %(default)s)")
    parser.add_argument("--output", type=Path, default=None,
                        help="the PNG to write (default <case>/sloshing.png)")
    arguments = parser.parse_args(argv)
    for name in ("length", "depth"):
        if not getattr(arguments, name) > 0.0:
            parser.error(f"--{name} must be positive, got {getattr(arguments, name)}")
    return arguments


def spacing_of(case: Path) -> float:
    """The lattice spacing l0 from system/particleGenDict (the water spans L - l0)."""
    try:
        return damBreakRun.get_number(case / "system" / "particleGenDict", "spacing")
    except (KeyError, ValueError) as error:
        sys.exit(f"{Path(sys.argv[0]).name}: error: {error.args[0]}")


def read_gauges(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """Time and left - right water height from the waterHeight probe (restarts joined)."""
    try:
        t, left = dbd.load_probe(case, "waterHeight", "left")
        _, right = dbd.load_probe(case, "waterHeight", "right")
    except dbd.DataError as error:
        sys.exit(f"plotSloshing.py: error: {error} (system/sampleDict needs the waterHeight set "
                 "with gauges `left` and `right`)")
    if len(t) < 2:
        sys.exit(f"plotSloshing.py: error: {case}/postProcessing/waterHeight: fewer than two "
                 "samples")
    return t, left - right


def main(argv: list[str] | None = None) -> int:
    arguments = parse_arguments(argv)
    case = arguments.case
    l0 = spacing_of(case)
    water = arguments.length - l0
    theory = sloshingPeriod.linear_period(water, arguments.depth)
    t, difference = read_gauges(case)
    print(f"Linear theory: water {water:g} m long, {arguments.depth:g} m deep: "
          f"T = {theory:.4f} s")

    figure, axes = plt.subplots(figsize=(8, 4))
    axes.plot(t, difference * 1000, lw=1, label="mpsFoam: left - right gauge")
    fitted = t[-1] - t[0] >= theory
    if fitted:
        T, decay, misfit = sloshingPeriod.fit_damped_cosine(t, difference, theory)
        print(f"Fitted period T = {T:.4f} s ({100 * (T / theory - 1):+.1f} % from linear "
              f"theory), decay rate {decay:.2f} per s, RMS misfit {1000 * misfit:.2f} mm, over "
              f"{t[0]:g} to {t[-1]:g} s")
        axes.plot(t, 1000 * sloshingPeriod.damped_cosine(t, difference, T, decay), "--", lw=1,
                  label=f"fit: T = {T:.3f} s, decay {decay:.2f}/s")
    else:
        print(f"Run of {t[-1] - t[0]:g} s, shorter than one period: not fitted")
    amplitude = difference[0]
    axes.plot(t, 1000 * amplitude * np.cos(2 * np.pi * t / theory), ":", lw=1,
              label=f"linear theory: T = {theory:.3f} s, undamped")
    axes.set_xlabel("t (s)")
    axes.set_ylabel("left - right water height (mm)")
    axes.legend(loc="upper right", fontsize=8)
    axes.set_title(f"First sloshing mode, l0 = {l0:g} m")
    atomicWrite.write_plot(figure, arguments.output or case / "sloshing.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
