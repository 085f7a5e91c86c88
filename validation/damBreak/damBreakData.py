# SPDX-License-Identifier: GPL-3.0-or-later
"""Dam-break data for the validation scripts: experiments, mps probe CSVs, scalings, errors.

The experiments are the files in validation/validation-data/ (provenance in its README.md).
The simulation side is what mpsFoam's in-run probes write,
postProcessing/<probeSet>/<startTime>/<field>.csv with the header ``time,<field>`` (time in s,
value in m); a run restarted from a later time adds another <startTime> folder, and the
readers join them.

Nondimensional forms (column of width L and height 2L at the back wall x = 0, g = 9.81 as in
the data README):
    surge front     T   = t sqrt(2 g / L),  Z/L
    column height   tau = t sqrt(g / L),    H/(2L)

Example:
    import damBreakData as dbd
    front = dbd.surge_front("tutorials/damBreak", L=0.146)
    for experiment in dbd.surge_front_experiments():
        table = dbd.compare(front, experiment)
        print(experiment.label, table.rms_relative_error())
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

G = 9.81  # m/s^2, the value the experimental scalings use
L_DEFAULT = 0.146  # m, Koshizuka & Oka's column width and the damBreak tutorial's L
DATA_DIR = Path(__file__).resolve().parents[1] / "validation-data"


class DataError(Exception):
    """A missing or malformed input file, worded for the user (no traceback needed)."""


@dataclass(frozen=True)
class Series:
    """One curve: x (a nondimensional time) against y, with a legend label."""

    label: str
    x: np.ndarray
    y: np.ndarray


def read_csv(path: Path, columns: Sequence[str], exact: bool = False) -> dict[str, np.ndarray]:
    """Numeric columns of a one-header-line CSV, by name.

    columns must all be in the header (exact=True: the header must be exactly these names,
    in this order). Raises DataError naming the file and line on any problem.
    """
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: file not found")
    with path.open(newline="") as stream:
        rows = list(csv.reader(stream))
    if not rows:
        raise DataError(f"{path}: empty file, expected the header '{','.join(columns)}'")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in columns if name not in header]
    if (exact and header != list(columns)) or missing:
        raise DataError(
            f"{path}:1: header is '{','.join(header)}', expected '{','.join(columns)}'"
        )
    index = [header.index(name) for name in columns]
    values = []
    for number, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        try:
            values.append([float(row[i]) for i in index])
        except (ValueError, IndexError):
            raise DataError(
                f"{path}:{number}: expected {len(header)} numbers, found '{','.join(row)}'"
            ) from None
    if not values:
        raise DataError(f"{path}: a header but no data rows")
    table = np.array(values, dtype=float)
    return {name: table[:, k] for k, name in enumerate(columns)}


# ---- experiments -------------------------------------------------------------------------


def surge_front_experiments(data_dir: Path = DATA_DIR) -> list[Series]:
    """Front position Z/L against T = t sqrt(2g/L): Martin & Moyce 1952 (table and Fig. 3,
    a = 2.25 in, n^2 = 2) and Koshizuka & Oka 1996."""
    table = read_csv(
        data_dir / "martin_moyce_1952_n2_2_a2.25in_surge_front_table.csv",
        ["T_t_sqrt_2g_over_a", "Z_z_over_a"],
    )
    figure = read_csv(
        data_dir / "martin_moyce_1952_n2_2_surge_front_fig3_digitised.csv",
        ["a_inch", "T_t_sqrt_2g_over_a", "Z_z_over_a"],
    )
    wide = np.isclose(figure["a_inch"], 2.25)
    koshizuka = read_csv(
        data_dir / "koshizuka_oka_1996_surge_front_experiment.csv",
        ["T_t_sqrt_2g_over_L", "Z_z_over_L"],
    )
    return [
        Series("Martin & Moyce 1952, table (a = 2.25 in)",
               table["T_t_sqrt_2g_over_a"], table["Z_z_over_a"]),
        Series("Martin & Moyce 1952, Fig. 3 (a = 2.25 in)",
               figure["T_t_sqrt_2g_over_a"][wide], figure["Z_z_over_a"][wide]),
        Series("Koshizuka & Oka 1996",
               koshizuka["T_t_sqrt_2g_over_L"], koshizuka["Z_z_over_L"]),
    ]


def column_height_experiments(data_dir: Path = DATA_DIR) -> list[Series]:
    """Residual column height H/(2L) against tau = t sqrt(g/L): Martin & Moyce 1952 table."""
    table = read_csv(
        data_dir / "martin_moyce_1952_n2_2_a2.25in_column_height_table.csv",
        ["tau_t_sqrt_g_over_a", "eta_h_over_2a"],
    )
    return [
        Series("Martin & Moyce 1952, table (a = 2.25 in)",
               table["tau_t_sqrt_g_over_a"], table["eta_h_over_2a"]),
    ]


# ---- simulation probes -------------------------------------------------------------------


def _time_name_value(folder: Path) -> float | None:
    try:
        value = float(folder.name)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def load_probe(case: Path, probe_set: str, field: str) -> tuple[np.ndarray, np.ndarray]:
    """(time, value) of the column field of postProcessing/<probe_set>/<start>/<probe_set>.csv,
    restarts joined: where a later start folder begins, the rows of earlier ones from that time
    on are dropped."""
    case = Path(case)
    root = case / "postProcessing" / probe_set
    starts = sorted(
        (value, folder)
        for folder in (root.iterdir() if root.is_dir() else [])
        if (value := _time_name_value(folder)) is not None
        and (folder / f"{probe_set}.csv").is_file()
    )
    if not starts:
        raise DataError(
            f"{root}/0/{probe_set}.csv: file not found (no probe output in case {case}: "
            f"has mpsFoam run there, with the '{probe_set}' probe?)"
        )
    pieces = [read_csv(folder / f"{probe_set}.csv", ["time", field]) for _, folder in starts]
    times, values = [], []
    for k, piece in enumerate(pieces):
        keep = np.ones(piece["time"].shape, dtype=bool)
        for later in pieces[k + 1:]:
            keep &= piece["time"] < later["time"][0]
        times.append(piece["time"][keep])
        values.append(piece[field][keep])
    time = np.concatenate(times)
    value = np.concatenate(values)
    order = np.argsort(time, kind="stable")
    return time[order], value[order]


def surge_front(case: Path, L: float = L_DEFAULT, label: str = "mps") -> Series:
    """Simulated front Z/L against T = t sqrt(2g/L), from postProcessing/surgeFront."""
    time, front = load_probe(case, "surgeFront", "surgeFront")
    return Series(label, time * math.sqrt(2.0 * G / L), front / L)


def column_height(case: Path, L: float = L_DEFAULT, label: str = "mps") -> Series:
    """Simulated height H/(2L) against tau = t sqrt(g/L), from postProcessing/columnHeight."""
    time, height = load_probe(case, "columnHeight", "columnHeight")
    return Series(label, time * math.sqrt(G / L), height / (2.0 * L))


# ---- comparison --------------------------------------------------------------------------


def interpolate_at(series: Series, x: np.ndarray) -> np.ndarray:
    """series.y linearly interpolated at x; NaN outside the range of series.x (no extrapolation)."""
    finite = np.isfinite(series.x) & np.isfinite(series.y)
    xs, ys = series.x[finite], series.y[finite]
    x = np.asarray(x, dtype=float)
    if xs.size == 0:
        return np.full(x.shape, np.nan)
    result = np.interp(x, xs, ys)
    result[(x < xs[0]) | (x > xs[-1])] = np.nan
    return result


@dataclass(frozen=True)
class Comparison:
    """Simulation at the experimental abscissae: x, experiment, simulation, relative error
    (NaN where the run does not reach x or the point is excluded)."""

    label: str
    x: np.ndarray
    experiment: np.ndarray
    simulation: np.ndarray
    relative_error: np.ndarray

    def compared(self) -> int:
        return int(np.count_nonzero(np.isfinite(self.relative_error)))

    def rms_relative_error(self) -> float:
        """Root mean square of the relative error over the compared points (NaN if none)."""
        error = self.relative_error[np.isfinite(self.relative_error)]
        return float(np.sqrt(np.mean(error**2))) if error.size else math.nan


def compare(simulation: Series, experiment: Series, y_max: float | None = None) -> Comparison:
    """Relative error (sim - exp)/exp at the experiment's abscissae; points with an
    experimental y above y_max (e.g. beyond the tank's end wall) are left out."""
    sim = interpolate_at(simulation, experiment.x)
    with np.errstate(divide="ignore", invalid="ignore"):
        error = np.where(experiment.y != 0.0, (sim - experiment.y) / experiment.y, np.nan)
    if y_max is not None:
        error = np.where(experiment.y > y_max, np.nan, error)
    return Comparison(experiment.label, experiment.x, experiment.y, sim, error)


def arrival(series: Series, level: float) -> float:
    """First x at which series.y reaches level, linearly interpolated; NaN if never."""
    above = np.nonzero(series.y >= level)[0]
    if above.size == 0:
        return math.nan
    k = int(above[0])
    if k == 0:
        return float(series.x[0])
    x0, x1, y0, y1 = series.x[k - 1], series.x[k], series.y[k - 1], series.y[k]
    return float(x0 + (level - y0) * (x1 - x0) / (y1 - y0))
