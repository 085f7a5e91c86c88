# SPDX-License-Identifier: GPL-3.0-or-later
"""What the shortened hard cases of ctest share (shortSloshing.py, shortWetBed.py): run a case
folder on one thread, measure it as stabilityMatrix does (measureRun.py), print each check and
fail on any.

    row = shortCase.run(case)    # with e_shifting, e_pressure_rise if energyBudget is on
    return shortCase.report(case, row, [(what, ok, value), ...])
"""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import measureRun  # noqa: E402
import stabilityMatrix  # noqa: E402


def run(case: Path) -> dict:
    """mpsParticleGen and mpsFoam on one thread (logs in the case), then the study's metrics."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    start = time.monotonic()
    status = 0
    for app in ("mpsParticleGen", "mpsFoam"):
        with (case / f"log.{app}").open("w") as log:
            status = subprocess.run([stabilityMatrix.binary(app), "-case", str(case)], stdout=log,
                                    stderr=subprocess.STDOUT, env=env).returncode
    return measureRun.measure(case, status, time.monotonic() - start)


def report(case: Path, row: dict, checks: list[tuple[str, bool, str]]) -> int:
    failed = 0
    for what, ok, value in checks:
        print(f"{'ok    ' if ok else 'FAILED'} {what}: {value}")
        failed += not ok
    print(f"case {case}, wall {row['wall_time']:.1f} s")
    return 1 if failed else 0
