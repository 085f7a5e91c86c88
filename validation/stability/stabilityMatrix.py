#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the case-by-scheme matrix of the stability study and writes its table and plots.

Each run is a case of makeCase.py with a scheme set of schemeSets.SCHEMES, run with
mpsParticleGen and mpsFoam on one thread (OMP_NUM_THREADS=1) in <work>/<run name> (run_name),
then measured from its log, its probe CSVs and its particles.vtu files by measureRun.py
(its docstring defines every column).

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
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import makeCase  # noqa: E402
import atomicWrite  # noqa: E402
from resultStore import RESULTS, all_rows, save_row  # noqa: E402
from measureRun import csv, measure  # noqa: E402
#: What the figures say of how they were made.
MACHINE = ("stabilityMatrix.py --cases ... --schemes ... [--fine | --spacing L] (README.md: the "
           "calls);\neach run on one thread of a 2-core machine shared with other builds and runs "
           "(load 2 to 14): wall times are upper bounds")


def binary(name: str) -> str:
    build = Path(os.environ.get("MPS_BUILD_DIR", makeCase.ROOT / "build"))
    candidate = build / "bin" / name
    return str(candidate) if candidate.is_file() else name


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
