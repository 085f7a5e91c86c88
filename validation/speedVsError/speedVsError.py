#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Speed against error: damBreak at three spacings and the scheme choices that matter.

Each row is tutorials/damBreak with a few keys changed (damBreakRun.py), run with mpsFoam to
--end-time (default 0.6 s: every experimental point of the front before the end wall and of
the column height is inside it), then scored by validation/damBreak/compare.py:
    front RMS    surge front Z vs Martin & Moyce 1952 table, RMS in units of L
    height RMS   column height H vs Martin & Moyce 1952 table, RMS in units of L
    dT(Z=3L)     front arrival at Z/L = 3, mps minus M&M table, in T = t sqrt(2g/L)
and costed from mpsFoam's summary (Wall time, Throughput). Results accumulate in
<output>/results.json (a row already there is not rerun unless --rerun), and every call
rewrites <output>/speedVsError.md and <output>/pareto.png from all rows present.

Examples:
    speedVsError.py --list
    speedVsError.py --only L10 L15            # the cheapest rows
    speedVsError.py                           # all rows (about an hour on one core)
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[0] / "damBreak"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import compare  # noqa: E402
import damBreakRun  # noqa: E402
import atomicWrite  # noqa: E402

L = 0.146
SPACINGS = {"L10": L / 10, "L15": L / 15, "L20": L / 20}

#: name -> (description, dictionary edits, keys removed); spacing rows first, then variants of
#: the L/15 tutorial, each changing one choice.
ROWS: dict[str, tuple[str, dict, dict]] = {
    "L10": ("tutorial schemes, l0 = L/10", {"particleGenDict": {"spacing": SPACINGS["L10"]}}, {}),
    "L15": ("tutorial schemes, l0 = L/15 (the tutorial)", {}, {}),
    "L20": ("tutorial schemes, l0 = L/20 (the paper's)",
            {"particleGenDict": {"spacing": SPACINGS["L20"]}}, {}),
    "L15-numberDensity": ("L/15, source numberDensity (the paper's) instead of mixed",
                          {"mpsSchemes": {"sourceTerm": "numberDensity"}}, {}),
    "L15-MPS": ("L/15, xmpsEpsilon 0 (MPS) instead of 0.01 (XMPS)",
                {"mpsSchemes": {"xmpsEpsilon": 0}}, {}),
    "L15-lap4": ("L/15, Laplacian radius 4.0 l0 (the paper's) instead of 2.1",
                 {"mpsSchemes": {"radius.laplacian": 4.0}}, {}),
    "L15-noShifting": ("L/15, no particle shifting (the paper's scheme) instead of the "
                       "tutorial's A = 4 (A = 2 before 2026-12-21)",
                       {}, {"mpsSchemes": ["shifting"]}),
    "L15-fixedDt": ("L/15, fixed dt = 1e-4 s (the paper's) instead of maxCo 0.2",
                    {"controlDict": {"deltaT": 1.0e-4}}, {"controlDict": ["maxCo"]}),
    # Between the two: is the front's gain with dt 1e-4 (Courant about 0.02) had more cheaply?
    "L15-maxCo0.1": ("L/15, maxCo 0.1 instead of 0.2", {"controlDict": {"maxCo": 0.1}}, {}),
    "L15-maxCo0.05": ("L/15, maxCo 0.05 instead of 0.2", {"controlDict": {"maxCo": 0.05}}, {}),
}


def run_row(name: str, work: Path, end_time: float, threads: int) -> dict:
    description, edits, remove = ROWS[name]
    edits = {key: dict(value) for key, value in edits.items()}
    edits.setdefault("controlDict", {}).update({"endTime": end_time, "writeInterval": end_time})
    # The tutorial's column-height band (0.015 m from the back wall) is narrower than 1.5 l0 at
    # L/10, where the first fluid column leaves it and the probe reads 0: widen it there.
    spacing = edits.get("particleGenDict", {}).get("spacing", SPACINGS["L15"])
    edits.setdefault("sampleDict", {})["sets.columnHeight.width"] = max(0.015, 1.5 * spacing)
    case = damBreakRun.prepare(work / name, edits, remove)
    cost = damBreakRun.run(case, threads)
    evaluation = compare.evaluate(case, L)
    arrival = next(a for a in evaluation.arrivals
                   if a.level == 3.0 and a.reference.startswith("Martin & Moyce 1952, table"))
    return {
        "name": name,
        "description": description,
        "end_time": end_time,
        "threads": threads,
        **cost,
        "front_rms": evaluation.error("surge front Z", "Martin & Moyce 1952, table").rms,
        "front_max": evaluation.error("surge front Z", "Martin & Moyce 1952, table").max,
        "height_rms": evaluation.error("column height H", "Martin & Moyce").rms,
        "arrival3_error": arrival.mps - arrival.experiment,
    }


def fmt(value: float, digits: int = 3) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def pareto(rows: list[dict], error: str) -> set[str]:
    """Rows no other row beats on both wall time and the error."""
    best = set()
    for row in rows:
        if not any(o["wall_time"] <= row["wall_time"] and o[error] <= row[error]
                   and (o["wall_time"], o[error]) != (row["wall_time"], row[error])
                   for o in rows):
            best.add(row["name"])
    return best


def markdown(rows: list[dict]) -> str:
    front, height = pareto(rows, "front_rms"), pareto(rows, "height_rms")
    lines = [
        "| row | what | particles | steps | wall s | particle-steps/s | front RMS (L) | "
        "front max (L) | height RMS (L) | dT at Z=3L | Pareto (front, height) |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|:---:|",
    ]
    for r in rows:
        wins = [k for k, best in (("front", front), ("height", height)) if r["name"] in best]
        lines.append(
            f"| {r['name']} | {r['description']} | {int(r['particles'])} | {int(r['steps'])} | "
            f"{r['wall_time']:.1f} | {r['throughput']:.3g} | {fmt(r['front_rms'])} | "
            f"{fmt(r['front_max'])} | {fmt(r['height_rms'])} | "
            f"{fmt(r['arrival3_error'], 2)} | "
            f"{', '.join(wins)} |")
    missing = [name for name in ROWS if name not in {r["name"] for r in rows}]
    note = f"\nNot run yet: {', '.join(missing)}.\n" if missing else "\n"
    end_times = sorted({r["end_time"] for r in rows})
    threads = sorted({r["threads"] for r in rows})
    return (f"damBreak to t = {', '.join(f'{t:g}' for t in end_times)} s on "
            f"{', '.join(map(str, threads))} thread(s); errors against the Martin & Moyce "
            "(1952) tables in units of L; dT in t sqrt(2g/L).\n\n" + "\n".join(lines) + "\n"
            + note)


def plot(rows: list[dict], path: Path) -> None:
    """Error against wall time, one panel per error, each with its Pareto front."""
    figure, panels = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for axes, error, label in ((panels[0], "front_rms", "surge front RMS error (L)"),
                               (panels[1], "height_rms", "column height RMS error (L)")):
        best = pareto(rows, error)
        for r in rows:
            axes.plot(r["wall_time"], r[error], "o", color="C3" if r["name"] in best else "C0")
            axes.annotate(r["name"], (r["wall_time"], r[error]), fontsize="small",
                          xytext=(4, 4), textcoords="offset points")
        front = sorted((r for r in rows if r["name"] in best), key=lambda r: r["wall_time"])
        axes.step([r["wall_time"] for r in front], [r[error] for r in front], where="post",
                  linestyle="--", color="C3", linewidth=0.8, label="Pareto front")
        axes.set_xscale("log")
        axes.set_xlabel("wall time (s)")
        axes.set_ylabel(label + " vs Martin & Moyce 1952")
        axes.grid(True, which="both", linewidth=0.4, alpha=0.6)
        axes.legend(fontsize="small")
    figure.suptitle("damBreak: speed against error")
    atomicWrite.save_figure(figure, path, dpi=150)
    plt.close(figure)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", choices=list(ROWS), help="rows to run")
    parser.add_argument("--list", action="store_true", help="list the rows and exit")
    parser.add_argument("--rerun", action="store_true", help="rerun rows already in results")
    parser.add_argument("--end-time", type=float, default=0.6, help="s (default 0.6)")
    parser.add_argument("--threads", type=int, default=1, help="OpenMP threads (default 1)")
    parser.add_argument("--work", type=Path, default=Path("speedVsError-runs"),
                        help="folder for the run cases (default ./speedVsError-runs)")
    parser.add_argument("--output", type=Path, default=HERE / "results")
    arguments = parser.parse_args(argv)
    if arguments.list:
        for name, (description, _, _) in ROWS.items():
            print(f"{name:<20} {description}")
        return 0
    arguments.output.mkdir(parents=True, exist_ok=True)
    store = arguments.output / "results.json"
    results = json.loads(store.read_text()) if store.is_file() else {}
    for name in arguments.only or list(ROWS):
        if name in results and not arguments.rerun:
            continue
        print(f"Running {name}: {ROWS[name][0]}", flush=True)
        try:
            results[name] = run_row(name, arguments.work, arguments.end_time, arguments.threads)
        except (damBreakRun.RunError, compare.dbd.DataError) as error:
            print(f"speedVsError.py: error: {error}", file=sys.stderr)
            return 1
        atomicWrite.write_text(store, json.dumps(results, indent=1) + "\n")
    rows = [results[name] for name in ROWS if name in results]
    if not rows:
        print("no results yet")
        return 0
    table = markdown(rows)
    print(table)
    atomicWrite.write_text(arguments.output / "speedVsError.md", table)
    plot(rows, arguments.output / "pareto.png")
    print(f"Wrote {arguments.output / 'speedVsError.md'} and {arguments.output / 'pareto.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
