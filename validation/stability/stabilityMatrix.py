#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the case-by-scheme matrix of the stability study and writes its table and plots.

Each run is a case of makeCase.py with a scheme set of schemeSets.SCHEMES, run with
mpsParticleGen and mpsFoam on one thread (OMP_NUM_THREADS=1) in <work>/<run name> (run_name),
then measured from its log, its probe CSVs and its particles.vtu files:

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

Results accumulate in results/results.json, or the --store named (a run already in any
results*.json is not rerun unless --rerun, and a rerun moves it to the store); every call
rewrites results/stability.md and the PNG plots from all rows present (sloshing.png from the
curves the sloshing rows store, and only when every sloshing run that ran to its end has one).

Examples:
    stabilityMatrix.py --list
    stabilityMatrix.py --cases sloshing wetBed --schemes tutorial HS ECS
    stabilityMatrix.py --cases stillTank --schemes tutorial --fine
    stabilityMatrix.py --report                  # table and plots only
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "sloshing"))

import makeCase  # noqa: E402
from particlePaths import drift, lost_split, time_folders  # noqa: E402
import sloshingPeriod  # noqa: E402
import atomicWrite  # noqa: E402
from resultStore import RESULTS, all_rows, save_row  # noqa: E402
from energyBudget import energy_budget  # noqa: E402
TAU = 0.05  # s, the window of the slow part of the pressure
#: What the figures say of how they were made.
MACHINE = ("stabilityMatrix.py --cases ... --schemes ... [--fine | --spacing L] (README.md: the "
           "calls);\neach run on one thread of a 2-core machine shared with other builds and runs "
           "(load 2 to 14): wall times are upper bounds")


def binary(name: str) -> str:
    build = Path(os.environ.get("MPS_BUILD_DIR", makeCase.ROOT / "build"))
    candidate = build / "bin" / name
    return str(candidate) if candidate.is_file() else name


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


def largest_rise(e: np.ndarray) -> float:
    return float(np.max(e - np.minimum.accumulate(e))) if len(e) else math.nan


def largest_rise_window(t: np.ndarray, e: np.ndarray) -> list[float]:
    """[from, to] of the largest rise: the time of the low it rose from and of its peak, which
    tell a start-up transient from a rise late in the run"""
    if not len(e):
        return [math.nan, math.nan]
    peak = int(np.argmax(e - np.minimum.accumulate(e)))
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
    if info["case"] == "stillTank" and time_folders(case):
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


def run_name(case_name: str, scheme: str, fine: bool, spacing: float | None = None,
             write_interval: float | None = None) -> str:
    fine, spacing = makeCase.named_spacing(case_name, fine, spacing)
    return (f"{case_name}-{scheme}" + ("-fine" if fine and not spacing else "")
            + (f"-l0{spacing:.4g}" if spacing else "")
            + (f"-w{write_interval:g}" if write_interval else ""))


def run(case_name: str, scheme: str, fine: bool, work: Path, end_time: float | None,
        spacing: float | None = None, write_interval: float | None = None) -> dict:
    name = run_name(case_name, scheme, fine, spacing, write_interval)
    case = makeCase.make(case_name, work / name, fine, scheme, end_time, spacing, write_interval)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    wall, status = 0.0, 0
    for app in ("mpsParticleGen", "mpsFoam"):
        with (case / f"log.{app}").open("w") as stream:
            start = time.monotonic()
            status = subprocess.run([binary(app), "-case", str(case)], stdout=stream,
                                    stderr=subprocess.STDOUT, env=env).returncode
            wall = time.monotonic() - start
        if status != 0 and app == "mpsParticleGen":
            raise RuntimeError(f"mpsParticleGen failed in {case}: see its log")
    row = measure(case, status, wall)
    row.update(name=name, case=case_name, schemes=scheme,
               fine=row["spacing"] < makeCase.CASES[case_name][1] * (1 - 1e-9))
    return row


# --- report -------------------------------------------------------------------------------

def num(value, digits=3, scale=1.0) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    return f"{value * scale:.{digits}g}"


def rise_window(row: dict) -> str:
    """' (from t1 s over dt s)' of the largest energy rise, for the rows measured since it is
    stored: a one-step rise and a slow one read apart"""
    window = row.get("e_rise_window")
    if not window or row["e_rise"] <= 0 or not all(map(math.isfinite, window)):
        return ""
    return f" (from {window[0]:.4g} s over {window[1] - window[0]:.2g} s)"


def markdown(rows: list[dict]) -> str:
    lines = ["| case | l0 (m) | schemes | ran to end | lost | lost over top | in wall | max dn | mean rms dn | "
             "p noise (Pa) | mean p (Pa) | E rise (J) | E rise / KE max | E by shifting (J) | "
             "E pressure rises (J) | drift max / median (l0) | period (s) / theory | steps | wall s | run |",
             "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---|"]
    for r in rows:
        ran = "yes" if r["ran"] else f"**no**, stopped at {r['reached']:.3g} s"
        drift_text = (f"{r['drift_max']:.2f} / {r['drift_median']:.2f}" if "drift_max" in r
                      else "")
        period_text = (f"{r['period']:.3f} / {r['period_theory']:.3f} "
                       f"({100 * (r['period'] / r['period_theory'] - 1):+.1f} %, decay "
                       f"{r['decay']:.2f}/s)" if "decay" in r and r["ran"] else "")
        lines.append(
            f"| {r['case']} | {r['spacing']:.4g} | {r['schemes']} | {ran} | {r['lost']} | "
            f"{r.get('lost_over_top', '-')} | "
            f"{r['in_wall']} | {num(r['dn_max'])} | {num(r['dn_rms'])} | {num(r['p_noise'])} | "
            f"{num(r['p_mean'])} | {num(r['e_rise'])}{rise_window(r)} | "
            f"{num(r['e_rise'] / r['ke_max'] if r['ke_max'] > 0 else math.nan, 2, 100)} % | "
            f"{num(r.get('e_shifting'))} | {num(r.get('e_pressure_rise'))} | "
            f"{drift_text} | {period_text} | {r['steps']} | {r['wall_time']:.0f} | {r['name']} |")
    return "\n".join(lines) + "\n"


def plots(rows: list[dict]) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def case_label(r):
        return f"{r['case']}\nl0 {r['spacing']:.3g} m, {r['end_time']:g} s"

    cases = list(dict.fromkeys(case_label(r) for r in rows))
    schemes = list(dict.fromkeys(r["schemes"] for r in rows))
    metrics = [("p_noise", "floor pressure noise (Pa)", True),
               ("e_rise", "largest rise of total energy (J or J/m)", True),
               ("dn_max", "max |n - n0| / n0, interior fluid", True),
               ("in_wall", "most fluid particles in a wall", False)]
    figure, panels = plt.subplots(len(metrics), 1, figsize=(16, 3.4 * len(metrics)),
                                  constrained_layout=True)
    width = 0.8 / max(1, len(schemes))
    for axes, (key, label, log) in zip(panels, metrics):
        for s, scheme in enumerate(schemes):
            xs, ys, failed = [], [], []
            for c, case in enumerate(cases):
                for r in rows:
                    if (r["schemes"] == scheme and case_label(r) == case
                            and math.isfinite(r[key]) and (r[key] > 0 or not log)):
                        xs.append(c + (s - len(schemes) / 2 + 0.5) * width)
                        ys.append(r[key])
                        failed.append(not r["ran"])
            bars = axes.bar(xs, ys, width, label=scheme, color=plt.cm.tab20(list(makeCase.SCHEMES).index(scheme) % 20))
            for bar, bad in zip(bars, failed):
                if bad:
                    bar.set_hatch("//")
                    bar.set_edgecolor("k")
        axes.set_xticks(range(len(cases)), cases, fontsize="x-small")
        axes.set_ylabel(label, fontsize="small")
        if log and any(bar.get_height() > 0 for bar in axes.patches):
            axes.set_yscale("log")
        axes.grid(True, axis="y", linewidth=0.4, alpha=0.6)
    from matplotlib.patches import Patch  # one patch per set: a panel may lack some sets' bars
    panels[0].legend(handles=[Patch(color=plt.cm.tab20(list(makeCase.SCHEMES).index(scheme) % 20),
                                    label=scheme) for scheme in schemes],
                     ncol=1, fontsize="small", loc="upper left", bbox_to_anchor=(1.0, 1.0))
    panels[0].set_title("stability matrix (hatched: the run stopped before its end)")
    figure.supxlabel(MACHINE, fontsize="x-small")
    atomicWrite.save_figure(figure, RESULTS / "stability.png", dpi=72)
    plt.close(figure)


def sloshing_plot(work: Path, rows: list[dict]) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves, missing = [], []
    for r in rows:
        if r["case"] != "sloshing" or not r["ran"]:
            continue  # the runs that stopped early are in the table
        if "sloshing_curve" in r:
            curves.append((r, np.array(r["sloshing_curve"][0]), np.array(r["sloshing_curve"][1])))
        elif (work / r["name"]).exists():
            _, h = csv(work / r["name"], "waterHeight")
            curves.append((r, h[:, 0], h[:, 1] - h[:, 2]))
        else:
            missing.append(r["name"])
    if missing:
        # A plot without them would replace one that has them: keep it.
        print(f"{RESULTS / 'sloshing.png'} left as it is: no curve stored for "
              f"{', '.join(missing)} and no run folder in {work} (rerun them, or --remeasure "
              f"with their folders, to store one)")
        return
    if not curves:
        return
    figure, axes = plt.subplots(figsize=(10, 4), constrained_layout=True)
    for drawn, (r, t, dh) in enumerate(curves):
        axes.plot(t, dh, label=f"{r['schemes']}, l0 {r['spacing']:g} m",
                  linewidth=0.9, color=plt.cm.tab10(drawn % 10))
    T = next(r["period_theory"] for r in rows if r["case"] == "sloshing")
    for k in range(1, 8):
        axes.axvline(k * T, color="k", linewidth=0.4, linestyle=":")
    axes.set_xlabel("t (s); dotted: multiples of the linear-theory period")
    axes.set_ylabel("waterHeight left - right (m)")
    axes.set_title("sloshing (makeCase.py sloshing [--fine]): the runs that reached 5 s")
    figure.supxlabel(MACHINE, fontsize="x-small")
    axes.legend(fontsize="small", ncol=3)
    atomicWrite.save_figure(figure, RESULTS / "sloshing.png", dpi=80)
    plt.close(figure)


def report(rows: list[dict], work: Path) -> None:
    RESULTS.mkdir(exist_ok=True)
    rows = all_rows(rows)
    order = {name: k for k, name in enumerate(makeCase.CASES)}
    rows.sort(key=lambda r: (order[r["case"]], -r["spacing"], list(makeCase.SCHEMES).index(
        r["schemes"]), r["name"]))
    atomicWrite.write_text(
        RESULTS / "stability.md",
        "Written by stabilityMatrix.py (columns: its docstring and README.md). One thread per "
        "run on the shared 2-core machine.\n\n" + markdown(rows))
    plots(rows)
    sloshing_plot(work, rows)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", default=list(makeCase.CASES),
                        choices=list(makeCase.CASES))
    parser.add_argument("--schemes", nargs="+", default=list(makeCase.SCHEMES),
                        choices=list(makeCase.SCHEMES))
    parser.add_argument("--fine", action="store_true", help="the finer spacing of each case")
    parser.add_argument("--end-time", type=float, help="override every case's end time")
    parser.add_argument("--spacing", type=float,
                        help="any other l0 (m) than the default or --fine one, e.g. damBreak's "
                             "L/20 = 0.0073 (the paper's); the run is named <case>-<set>-l0<l0>")
    parser.add_argument("--write-interval", type=float,
                        help="s between particles.vtu writes (<= 0.01 for the lost-particle "
                             "split); the run is named ...-w<interval>")
    parser.add_argument("--work", type=Path, default=HERE / "run", help="run folders")
    parser.add_argument("--rerun", action="store_true")
    parser.add_argument("--report", action="store_true", help="only rewrite table and plots")
    parser.add_argument("--remeasure", action="store_true",
                        help="measure every stored run (of --cases and --schemes) again from "
                             "its folder (after a change of the metrics); status and wall time "
                             "are kept")
    parser.add_argument("--store", default="results.json",
                        help="the results file in results/ (one per concurrent matrix); the "
                             "table and plots take the rows of every results*.json there")
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args(argv)
    if args.list:
        return makeCase.main(["--list"])
    RESULTS.mkdir(exist_ok=True)
    store = RESULTS / args.store
    rows = json.loads(store.read_text()) if store.exists() else []
    if args.remeasure:
        for k, r in enumerate(rows):
            case = args.work / r["name"]
            if case.exists() and r["case"] in args.cases and r["schemes"] in args.schemes:
                fresh = measure(case, r["status"], r["wall_time"])
                rows[k] = {**fresh, **{key: r[key] for key in
                                       ("name", "case", "schemes", "fine")}}
                rows[k]["fine"] = r["spacing"] < makeCase.CASES[r["case"]][1] * (1 - 1e-9)
        atomicWrite.write_text(store, json.dumps(rows, indent=1))
    if not args.report and not args.remeasure:
        for case in args.cases:
            for scheme in args.schemes:
                name = run_name(case, scheme, args.fine, args.spacing, args.write_interval)
                if any(r["name"] == name for r in all_rows(rows)) and not args.rerun:
                    continue
                print(f"running {name}", flush=True)
                row = run(case, scheme, args.fine, args.work, args.end_time, args.spacing,
                          args.write_interval)
                rows = save_row(store, rows, row)
                print(f"  ran {row['ran']} reached {row['reached']:.4g} s, "
                      f"wall {row['wall_time']:.0f} s", flush=True)
                report(rows, args.work)
    report(rows, args.work)
    print(RESULTS / "stability.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
