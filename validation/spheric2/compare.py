#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""SPHERIC Test 2 (Kleefsman et al. 2005) against the MARIN record: table and plots.

Reads the case's in-run probes
    postProcessing/waterHeight/<t>/waterHeight.csv            time,H1,H2,H3,H4        (s, m)
    postProcessing/pressure/<t>/pressure.csv                  time,P1..P8             (s, Pa)
    postProcessing/pressureFiltered/<t>/pressureFiltered.csv  the same, 5 ms low-pass
and validation-data/spheric_test2_kleefsman2005_measured.csv (columns and the H1/H3 swap in
its README, section 3a). Prints and writes <output>/validation.md:
  * heights H1-H4: RMS and max of H_mps - H_exp over the measured samples the run covers (m);
  * pressures P1-P4 (the first impact, t < --impact-window): the peak of the record and of
    mps (raw and filtered) and the time of each peak.
and heights.png and pressures.png (P1-P8) against the measurement.

Examples:
    compare.py --case validation/spheric2/case
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[0] / "damBreak"))
import damBreakData as dbd  # noqa: E402  (CSV reader and restart-joining probe loader)
import atomicWrite  # noqa: E402

MEASURED = HERE.parents[0] / "validation-data" / "spheric_test2_kleefsman2005_measured.csv"
HEIGHTS = {"H1": "H1_x0.496_m", "H2": "H2_x0.992_m", "H3": "H3_x1.488_m", "H4": "H4_x2.638_m"}
PRESSURES = {f"P{k}": f"P{k}_Pa" for k in range(1, 9)}


def measured() -> dict[str, np.ndarray]:
    return dbd.read_csv(MEASURED, ["t_s", *HEIGHTS.values(), *PRESSURES.values()])


def probes(case: Path, probe_set: str, columns: list[str]) -> dict[str, np.ndarray]:
    """Columns of postProcessing/<set>/<start>/<set>.csv, restarts joined by start time."""
    root = case / "postProcessing" / probe_set
    starts = sorted((float(f.name), f) for f in root.iterdir() if f.is_dir()) \
        if root.is_dir() else []
    if not starts:
        raise dbd.DataError(f"{root}: no probe output (has mpsFoam run with sampleDict?)")
    pieces = [dbd.read_csv(f / f"{probe_set}.csv", ["time", *columns]) for _, f in starts]
    keep = []
    for k, piece in enumerate(pieces):
        mask = np.ones(piece["time"].shape, dtype=bool)
        for later in pieces[k + 1:]:
            mask &= piece["time"] < later["time"][0]
        keep.append({name: values[mask] for name, values in piece.items()})
    return {name: np.concatenate([p[name] for p in keep]) for name in ["time", *columns]}


def height_rows(sim, exp) -> list[str]:
    rows = ["| gauge | samples | RMS error (m) | max error (m) | RMS / 0.55 m |",
            "|---|---:|---:|---:|---:|"]
    t = exp["t_s"]
    covered = (t >= sim["time"][0]) & (t <= sim["time"][-1])
    for gauge, column in HEIGHTS.items():
        error = np.interp(t[covered], sim["time"], sim[gauge]) - exp[column][covered]
        rms = float(np.sqrt(np.mean(error**2)))
        rows.append(f"| {gauge} | {error.size} | {rms:.4f} | {np.max(np.abs(error)):.4f} | "
                    f"{100 * rms / 0.55:.1f} % |")
    return rows


def peak(t: np.ndarray, p: np.ndarray, window: float) -> tuple[float, float]:
    inside = t < window
    k = int(np.argmax(p[inside]))
    return float(p[inside][k]), float(t[inside][k])


def pressure_rows(raw, filtered, exp, window: float) -> list[str]:
    rows = ["| sensor | peak exp (Pa) | at (s) | peak mps raw (Pa) | at (s) | "
            "peak mps 5 ms filter (Pa) | at (s) | filtered peak error | arrival error (s) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for sensor in ("P1", "P2", "P3", "P4"):
        pe, te = peak(exp["t_s"], exp[PRESSURES[sensor]], window)
        pr, tr = peak(raw["time"], raw[sensor], window)
        pf, tf = peak(filtered["time"], filtered[sensor], window)
        rows.append(f"| {sensor} | {pe:.0f} | {te:.3f} | {pr:.0f} | {tr:.3f} | {pf:.0f} | "
                    f"{tf:.3f} | {100 * (pf - pe) / pe:+.0f} % | {tf - te:+.3f} |")
    return rows


def plot(sim, raw, filtered, exp, output: Path) -> list[Path]:
    end = float(sim["time"][-1])
    figure, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True, constrained_layout=True)
    for ax, (gauge, column) in zip(axes.flat, HEIGHTS.items()):
        ax.plot(exp["t_s"], exp[column], color="k", linewidth=0.8, label="MARIN (Kleefsman 2005)")
        ax.plot(sim["time"], sim[gauge], color="C0", linewidth=1.2, label="mps")
        ax.set_title(gauge)
        ax.set_ylabel("water height (m)")
        ax.set_xlim(0, max(end, 1.0))
        ax.grid(True, linewidth=0.4, alpha=0.6)
    axes[0, 0].legend(fontsize="small")
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    heights = output / "heights.png"
    atomicWrite.save_figure(figure, heights, dpi=130)
    plt.close(figure)

    figure, axes = plt.subplots(4, 2, figsize=(10, 10), sharex=True, constrained_layout=True)
    for k, (sensor, column) in enumerate(PRESSURES.items()):
        ax = axes[k % 4, k // 4]
        ax.plot(raw["time"], raw[sensor], color="C0", alpha=0.3, linewidth=0.5, label="mps raw")
        ax.plot(filtered["time"], filtered[sensor], color="C0", linewidth=1.2,
                label="mps, 5 ms filter")
        ax.plot(exp["t_s"], exp[column], color="k", linewidth=0.8, label="MARIN")
        ax.set_title(sensor)
        ax.set_ylabel("p (Pa)")
        ax.set_xlim(0, max(end, 1.0))
        ax.grid(True, linewidth=0.4, alpha=0.6)
    axes[0, 0].legend(fontsize="small")
    pressures = output / "pressures.png"
    atomicWrite.save_figure(figure, pressures, dpi=130)
    plt.close(figure)
    return [heights, pressures]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", type=Path, required=True)
    parser.add_argument("--impact-window", type=float, default=1.0,
                        help="s: peaks of P1-P4 are searched before this time (default 1)")
    parser.add_argument("--output", type=Path, help="default: the case folder")
    arguments = parser.parse_args(argv)
    case, output = arguments.case, arguments.output or arguments.case
    try:
        exp = measured()
        sim = probes(case, "waterHeight", list(HEIGHTS))
        raw = probes(case, "pressure", list(PRESSURES))
        filtered = probes(case, "pressureFiltered", list(PRESSURES))
    except dbd.DataError as error:
        print(f"compare.py: error: {error}", file=sys.stderr)
        return 1
    output.mkdir(parents=True, exist_ok=True)
    text = "\n".join([
        f"# SPHERIC Test 2: {case.resolve().name}, t = 0 to {sim['time'][-1]:.3g} s", "",
        "Water heights against the MARIN record (Kleefsman et al. 2005):", "",
        *height_rows(sim, exp), "",
        f"First impact on the box face, peaks before t = {arguments.impact_window:g} s:", "",
        *pressure_rows(raw, filtered, exp, arguments.impact_window), ""])
    print(text)
    atomicWrite.write_text(output / "validation.md", text)
    for path in plot(sim, raw, filtered, exp, output):
        print(f"Wrote {path}")
    print(f"Wrote {output / 'validation.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
