#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A shortened hard case of ctest (label validation): the wet-bed dam break of makeCase.py at
l0 = 0.01 m (a 0.4 x 0.3 m column falling into a 0.03 m layer) to 0.8 s, past the plunging
jet's impact, with the damBreak tutorial's mpsSchemes (set current) and the energy budget on,
on one thread, about 10 s. It guards the energy particle shifting puts in: the shift lifts the
layer under the free surface every step and the pressure drops it back, an energy that grows
steeply with the coefficient A (tutorials/damBreak/README.md, "Particle shifting"). Measured
2026-12-22 (AMD EPYC, one thread):

    A = 2 (the tutorial's): shifting's energy -2.37 J/m, largest rise of the total energy
        0.055 J/m, largest kinetic energy 72.0 J/m, 0 lost, 0 in a wall, 7 s
    A = 3: -3.68 J/m, 0.166 J/m, 72.1 J/m (it passes here; at l0 = 0.005 m to 1.5 s shifting
        put in 76 J/m: the check catches the steep end, not every A above 2)
    A = 4: shifting's energy +62.4 J/m, largest rise 8.0 J/m, largest kinetic energy 86.0 J/m

It fails unless:

    the run reaches its end                    (a blow-up stops mpsFoam)
    no fluid particle is lost or in a wall     (issue 7's bound for a default scheme)
    shifting's energy over the run < 5 % of the largest kinetic energy (-3.3 % measured;
        A = 4: +73 %)
    largest rise of the total energy < 5 % of the largest kinetic energy (A = 4: 9.3 %; with
        the eddy viscosity 12.9 %)

The largest rise is a few steps' pressure bursts and spreads widely from run to run: written at
ten intervals (0.0125 to 0.1 s, which moves the steps in their last digits; 2026-12-22, one
thread) it was 0 to 1.50 J/m (up to 2.1 % of the largest kinetic energy) with the tutorial's
schemes before the eddy viscosity and 0 to 2.45 J/m (3.5 %) with it, medians 0.10 and 0.13
J/m. The bound of 1 % it had until then lay inside that spread (3 of the ten runs without
the eddy viscosity rose more); 5 % lies above it and below A = 4's.

The bounds are fractions of the run's own largest kinetic energy; each lies between the
default's figure and A = 4's, about a decade below the latter.

    shortWetBed.py [--case DIR] [--shifting-coefficient A]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import makeCase  # noqa: E402
import shortCase  # noqa: E402

L0, END = 0.01, 0.8


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", type=Path)
    parser.add_argument("--shifting-coefficient", type=float,
                        help="A instead of the tutorial's (to see the check fail with 4)")
    args = parser.parse_args(argv)
    case = args.case or Path(tempfile.mkdtemp(prefix="mps-wetBed-"))
    makeCase.make("wetBed", case, scheme="current", end_time=END, spacing=L0)
    system = case / "system"
    if args.shifting_coefficient:
        makeCase.damBreakRun.set_key(system / "mpsSchemes", "shifting.coefficient",
                                     args.shifting_coefficient)
    row = shortCase.run(case)
    checks = [("ran to the end", row["ran"], f"reached {row['reached']:.4g} of {END} s")]
    if row["ran"]:  # the budget is in the summary of a run that ended
        shifting, ke = row["e_shifting"], row["ke_max"]
        checks += [
            ("no particle lost", row["lost"] == 0, f"{row['lost']} lost"),
            ("no particle in a wall", row["in_wall"] == 0, f"at most {row['in_wall']} in a wall"),
            ("shifting's energy < 5 % of the largest kinetic energy", shifting < 0.05 * ke,
             f"{shifting:+.3f} J/m, {shifting / ke:+.1%} of {ke:.2f} J/m"),
            ("largest rise of the total energy < 5 % of the largest kinetic energy",
             row["e_rise"] < 0.05 * ke, f"{row['e_rise']:.4f} J/m, {row['e_rise'] / ke:.2%}"),
        ]
    return shortCase.report(case, row, checks)


if __name__ == "__main__":
    sys.exit(main())
