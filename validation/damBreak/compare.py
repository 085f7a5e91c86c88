#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Dam break against experiment: error table (Markdown) and the paper's Figs. 10 and 11.

Reads (or, with --run, first makes) a damBreak case's in-run probes
postProcessing/surgeFront/<t>/surgeFront.csv and postProcessing/columnHeight/<t>/columnHeight.csv
and compares them, in the nondimensional form of Zhang & Wan (2011), with Martin & Moyce (1952)
and Koshizuka & Oka (1996) (validation-data/, read by damBreakData.py):
  * surge front Z/L against T = t sqrt(2g/L): error Z_mps - Z_exp in units of L, RMS and max
    over the experimental points the run covers, up to the end wall (Z/L <= 4);
  * column height H/(2L) against tau = t sqrt(g/L): error H_mps - H_exp in units of L;
  * front arrival T at Z/L = 2 and 3, mps against each experiment.
Prints the table, writes it to <output>/validation.md with surgeFront.png (Fig. 10) and
columnHeight.png (Fig. 11).

Examples:
    compare.py --case tutorials/damBreak
    compare.py --run /tmp/damBreak --end-time 1.0     # copy the tutorial, run it, compare
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import damBreakData as dbd
import damBreakRun
import atomicWrite

ARRIVAL_LEVELS = (2.0, 3.0)


@dataclass
class ErrorRow:
    quantity: str
    reference: str
    points: int
    rms: float  # in units of L
    max: float


@dataclass
class ArrivalRow:
    level: float
    reference: str
    mps: float
    experiment: float


@dataclass
class Evaluation:
    errors: list[ErrorRow] = field(default_factory=list)
    arrivals: list[ArrivalRow] = field(default_factory=list)

    def error(self, quantity: str, reference_start: str) -> ErrorRow:
        return next(r for r in self.errors
                    if r.quantity == quantity and r.reference.startswith(reference_start))

    def markdown(self) -> str:
        lines = ["| quantity | reference | points | RMS error (L) | max error (L) |",
                 "|---|---|---:|---:|---:|"]
        lines += [f"| {r.quantity} | {r.reference} | {r.points} | {fmt(r.rms)} | {fmt(r.max)} |"
                  for r in self.errors]
        lines += ["", "| front arrival at Z/L | reference | T mps | T experiment | "
                  "difference |", "|---:|---|---:|---:|---:|"]
        lines += [f"| {a.level:g} | {a.reference} | {fmt(a.mps)} | {fmt(a.experiment)} | "
                  f"{fmt(a.mps - a.experiment, sign=True)} |" for a in self.arrivals]
        return "\n".join(lines) + "\n"


def fmt(value: float, sign: bool = False) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:+.3f}" if sign else f"{value:.3f}"


def error_row(quantity: str, simulation: dbd.Series, experiment: dbd.Series, scale: float,
              y_max: float | None = None) -> ErrorRow:
    """Errors (sim - exp) * scale at the experimental points the run covers."""
    sim = dbd.interpolate_at(simulation, experiment.x)
    keep = np.isfinite(sim)
    if y_max is not None:
        keep &= experiment.y <= y_max
    error = (sim[keep] - experiment.y[keep]) * scale
    if error.size == 0:
        return ErrorRow(quantity, experiment.label, 0, math.nan, math.nan)
    return ErrorRow(quantity, experiment.label, int(error.size),
                    float(np.sqrt(np.mean(error**2))), float(np.max(np.abs(error))))


def evaluate(case: Path, L: float = dbd.L_DEFAULT, front_limit: float = 4.0) -> Evaluation:
    front = dbd.surge_front(case, L)
    height = dbd.column_height(case, L)
    evaluation = Evaluation()
    fronts = dbd.surge_front_experiments()
    for experiment in fronts:
        evaluation.errors.append(error_row("surge front Z", front, experiment, 1.0, front_limit))
    for experiment in dbd.column_height_experiments():
        # H/(2L) to units of L: times 2.
        evaluation.errors.append(error_row("column height H", height, experiment, 2.0))
    for level in ARRIVAL_LEVELS:
        for experiment in fronts:
            evaluation.arrivals.append(ArrivalRow(level, experiment.label,
                                                  dbd.arrival(front, level),
                                                  dbd.arrival(experiment, level)))
    return evaluation


def plot(case: Path, L: float, front_limit: float, output: Path) -> list[Path]:
    """Fig. 10 (surge front) and Fig. 11 (column height) as two PNGs."""
    front, height = dbd.surge_front(case, L), dbd.column_height(case, L)
    figures = [
        ("surgeFront.png", front, dbd.surge_front_experiments(), r"$t\sqrt{2g/L}$", r"$Z/L$",
         "Surge front (Zhang & Wan 2011, Fig. 10)", (1.0, front_limit + 0.3)),
        ("columnHeight.png", height, dbd.column_height_experiments(), r"$t\sqrt{g/L}$",
         r"$H/(2L)$", "Column height at the back wall (Fig. 11)", (0.0, 1.05)),
    ]
    written = []
    for name, sim, experiments, xlabel, ylabel, title, ylim in figures:
        figure, axes = plt.subplots(figsize=(5.5, 4.5), constrained_layout=True)
        axes.plot(sim.x, sim.y, "-", color="C0", linewidth=1.8, label="mps")
        for k, experiment in enumerate(experiments):
            axes.plot(experiment.x, experiment.y, "osD^"[k], color=f"C{k + 1}",
                      markerfacecolor="none", label=experiment.label)
        axes.set_xlim(0.0, max(3.5, float(np.nanmax(sim.x))))
        axes.set_ylim(*ylim)
        axes.set_xlabel(xlabel)
        axes.set_ylabel(ylabel)
        axes.set_title(title)
        axes.grid(True, linewidth=0.4, alpha=0.6)
        axes.legend(fontsize="small")
        path = output / name
        atomicWrite.save_figure(figure, path, dpi=150)
        plt.close(figure)
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--case", type=Path, help="a damBreak case that has run")
    source.add_argument("--run", type=Path, metavar="DIR",
                        help="copy tutorials/damBreak to DIR, run it, then compare")
    parser.add_argument("--end-time", type=float, help="with --run: endTime in s")
    parser.add_argument("--threads", type=int, default=1, help="with --run (default 1)")
    parser.add_argument("--L", type=float, default=dbd.L_DEFAULT, help="column width in m")
    parser.add_argument("--front-limit", type=float, default=4.0,
                        help="Z/L of the end wall; experimental points beyond are not compared")
    parser.add_argument("--output", type=Path, help="folder for validation.md and the PNGs "
                        "(default: the case)")
    arguments = parser.parse_args(argv)
    case = arguments.case or arguments.run
    try:
        if arguments.run:
            edits = {"controlDict": {"endTime": arguments.end_time}} if arguments.end_time else {}
            damBreakRun.prepare(case, edits)
            cost = damBreakRun.run(case, arguments.threads)
            print(f"Ran {case}: {cost['wall_time']:.1f} s wall, "
                  f"{cost['throughput']:.3g} particle-steps/s")
        evaluation = evaluate(case, arguments.L, arguments.front_limit)
    except (dbd.DataError, damBreakRun.RunError) as error:
        print(f"compare.py: error: {error}", file=sys.stderr)
        return 1
    output = arguments.output or case
    output.mkdir(parents=True, exist_ok=True)
    table = (f"# Dam break against experiment: {case.resolve().name}\n\n"
             f"L = {arguments.L:g} m; errors in units of L (Z and H over L).\n\n"
             + evaluation.markdown())
    print(table)
    atomicWrite.write_text(output / "validation.md", table)
    for path in plot(case, arguments.L, arguments.front_limit, output):
        print(f"Wrote {path}")
    print(f"Wrote {output / 'validation.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
