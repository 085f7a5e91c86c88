# SPDX-License-Identifier: GPL-3.0-or-later
"""One run of the stability study measured from its case folder (stabilityMatrix.py, shortCase.py):
its log, its probe CSVs and its particles.vtu files give the row's columns,

    ran        the run reached endTime (else: the time it stopped at, mpsFoam's physics fault)
    lost       fluid particles removed for leaving the walls' box (mpsFoam's `removed`); the
               box is the wall and dummy particles' bounding box, open against gravity
    lost over top
               of the lost particles, those that left over the top of a wall rather than
               through one (lost_split()): a fluid id present in one particles.vtu and absent
               from the next was removed in between. Its path is its written positions (the
               last HISTORY writes) and then the gravity-only path x + v s + g s^2 / 2 from its
               last written state over the write gap; where that path last crosses, from inside
               to outside, one of the planes of the first wall layer across gravity (the inner
               faces of the side walls, at the wall particles' centres), it entered a wall's
               footprint: over the top if at a height above the walls' top (the highest wall
               or dummy particle's centre along -g). Every other lost particle counts as
               through a wall: it entered a wall's footprint at or below the top, was in one
               all along its written path, or left through the floor without crossing a side
               wall's plane. Only as good as the write interval: measured only for runs written
               at most every 0.01 s (--write-interval), "-" otherwise; results.json keeps each
               lost particle's last state and entry height (lost_detail). Since 2026-12-22
               mpsFoam counts them itself as they leave (no wall or dummy particle within 2 l0
               above them), and its count is the column's wherever the log has it; the paths'
               count is printed beside it where the two differ
    inWall     most fluid particles inside a wall at any sample (probe wallPenetration: nearer
               a dummy than a wall particle, with a wall or dummy particle above; since
               2026-12-15 fluid resting on an open wall's end face, with none above, is counted
               apart as on_wall_top, in results.json only)
    dn max     max over time of max |n - n0| / n0 over interior fluid (probe numberDensityError:
               n recomputed at the sampled positions; interior = the particle's 2 l0 cube and
               its neighbours hold at least 3/4 of their lattice points)
    dn rms     time mean of the interior RMS of (n - n0) / n0
    p noise    standard deviation of the floor pressure probe `bottom` after removing its slow
               part, a centred moving average over tau = 0.05 s (time-weighted: the running
               integral of p differenced over the window); the first and last tau/2 are left out
    E rise     largest rise of the fluid's total energy, max over t of E(t) - min_{s<=t} E(s),
               in J (J/m in 2D) and as a percentage of the largest kinetic energy of the run;
               results.json's e_rise_window: the times of the low it rose from and of its peak
    E by shifting, E pressure rises
               from mpsFoam's energy budget (energyBudget: on, since 2026-12-22; "-" for the
               rows measured before): the energy particle shifting changed over the run, and
               the sum of the rises of the steps whose pressure cycle (prediction, collision
               and correction together) raised it
    drift      still tank: max and median |x(t_end) - x(0)| / l0 over the fluid particles
    period     sloshing: period T and decay rate of a damped cosine fitted to waterHeight
               left - right (validation/sloshing/sloshingPeriod.py), against the
               linear theory (README)
    wall s     wall time of mpsFoam as measured here (the machine is shared: ratios only)
    run        the run's name (folder and results*.json key), run_name
"""
from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "sloshing"))

import makeCase  # noqa: E402
from particlePaths import drift, lost_split, time_folders  # noqa: E402
import sloshingPeriod  # noqa: E402
from energyBudget import energy_budget  # noqa: E402

TAU = 0.05  # s, the window of the slow part of the pressure


def csv(case: Path, name: str) -> tuple[list[str], np.ndarray]:
    path = case / "postProcessing" / name / "0" / f"{name}.csv"
    with path.open() as stream:
        header = stream.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def pressure_noise(t: np.ndarray, p: np.ndarray, tau: float = TAU) -> float:
    if len(t) < 3 or t[-1] - t[0] < 2 * tau:
        return math.nan
    integral = np.concatenate([[0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))])
    inside = (t >= t[0] + tau / 2) & (t <= t[-1] - tau / 2)
    slow = (np.interp(t[inside] + tau / 2, t, integral) -
            np.interp(t[inside] - tau / 2, t, integral)) / tau
    return float(np.std(p[inside] - slow))


def rises(e: np.ndarray) -> np.ndarray:
    """E(t) - min over s <= t of E(s) at each sample"""
    return e - np.minimum.accumulate(e)


def largest_rise(e: np.ndarray) -> float:
    return float(np.max(rises(e))) if len(e) else math.nan


def largest_rise_window(t: np.ndarray, e: np.ndarray) -> list[float]:
    """[from, to] of the largest rise: the time of the low it rose from and of its peak, which
    tell a start-up transient from a rise late in the run"""
    if not len(e):
        return [math.nan, math.nan]
    peak = int(np.argmax(rises(e)))
    return [float(t[int(np.argmin(e[:peak + 1]))]), float(t[peak])]


def solver_over_top(log: str) -> int | None:
    """mpsFoam's own count of the removed fluid that left over the walls' top (its summary's
    Removed line, or the last progress line of a run that stopped), None from binaries before
    2026-12-22 or a stopped run that had removed nothing"""
    summary = re.search(r"^Removed\s+\d+ fluid particles that left the domain: (\d+) over",
                        log, re.MULTILINE)
    if summary:
        return int(summary.group(1))
    progress = re.findall(r"removed = \d+ \((\d+) over the top\)", log)
    return int(progress[-1]) if progress else None


def measure(case: Path, status: int, wall: float) -> dict:
    text = (case / "case.txt").read_text()
    info = dict(line.split(" ", 1) for line in text.splitlines())
    l0, end = float(info["spacing"]), float(info["endTime"])
    log = (case / "log.mpsFoam").read_text()
    _, energy = csv(case, "energy")
    t = energy[:, 0]
    reached = float(t[-1])
    removed = [int(m) for m in re.findall(r"removed = (\d+)", log)]
    summary = re.search(r"^Removed\s+(\d+)", log, re.MULTILINE)
    lost = int(summary.group(1)) if summary else (removed[-1] if removed else 0)
    _, pen = csv(case, "wallPenetration")
    _, dn = csv(case, "numberDensityError")
    _, bottom = csv(case, "bottom")
    row = {
        "spacing": l0, "end_time": end, "reached": reached,
        "ran": status == 0 and abs(reached - end) < 1e-6 * max(1, end),
        "status": status, "lost": lost, "in_wall": int(pen[:, 1].max()),
        # onWallTop since 2026-12-15: fluid resting on an open wall's end face, counted in
        # in_wall before (the rows measured earlier have no on_wall_top)
        "on_wall_top": int(pen[:, 2].max()) if pen.shape[1] > 2 else None,
        "dn_max": float(dn[:, 1].max()), "dn_rms": float(dn[:, 2].mean()),
        "p_noise": pressure_noise(bottom[:, 0], bottom[:, 1]),
        "p_mean": float(bottom[:, 1].mean()),
        "e_rise": largest_rise(energy[:, 3]), "ke_max": float(energy[:, 1].max()),
        "e_rise_window": largest_rise_window(energy[:, 0], energy[:, 3]),
        "wall_time": wall,
        "steps": len(t) - 1,
    }
    row.update(energy_budget(log))
    over_top = solver_over_top(log)
    if over_top is not None:
        row["lost_over_top"] = over_top
    folders = time_folders(case)
    if len(folders) > 2 and float(folders[1].name) - float(folders[0].name) <= 0.0100001:
        split = lost_split(case, folders)
        by_paths = sum(1 for p in split if p["over_top"])
        if over_top is not None and by_paths != over_top:
            print(f"  {case.name}: {over_top} over the top by mpsFoam, {by_paths} by the "
                  "written paths (lost_detail)")
        row.setdefault("lost_over_top", by_paths)
        row["lost_found"] = len(split)
        row["lost_detail"] = split
        row["write_interval"] = float(folders[1].name) - float(folders[0].name)
    if info["case"] == "stillTank" and folders:
        row["drift_max"], row["drift_median"] = drift(case, l0)
    if info["case"] == "sloshing":
        header, heights = csv(case, "waterHeight")
        slosh = eval(info["sloshing"])  # the dict makeCase wrote
        theory = sloshingPeriod.linear_period(slosh["length"] - l0, slosh["depth"], makeCase.G)
        T, decay, misfit = sloshingPeriod.fit_damped_cosine(heights[:, 0], heights[:, 1] - heights[:, 2], theory)
        row.update(period=T, decay=decay, fit_rms=misfit, period_theory=theory,
                   periods=int((heights[-1, 0] - heights[0, 0]) / theory),
                   sloshing_curve=sloshing_curve(heights))
    return row


def sloshing_curve(heights: np.ndarray, every: float = 0.01) -> list[list[float]]:
    """waterHeight left - right every 0.01 s, [times, differences], for sloshing.png: the plot
    is drawn from the rows, so a report does not need the run folders (which are not kept)."""
    t = np.arange(heights[0, 0], heights[-1, 0] + 0.5 * every, every)
    dh = np.interp(t, heights[:, 0], heights[:, 1] - heights[:, 2])
    return [[round(float(v), 6) for v in t], [float(f"{v:.5g}") for v in dh]]
