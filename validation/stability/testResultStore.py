#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks of the stability study's bookkeeping (ctest stability_resultStore, label quick): a run
lives in one results*.json (save_row moves it, all_rows refuses one found in two files), two
matrices on one store keep each other's rows, a spacing given by value names the run as --fine
does, the largest energy rise is dated from its low to its peak, mpsFoam's count of the fluid
that left over the top is read from its log, and sloshing.png is drawn from the curves the rows
store, or left as it is when a row has none."""
from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import resultStore  # noqa: E402
import makeCase  # noqa: E402
import measureRun  # noqa: E402
import stabilityMatrix  # noqa: E402


def use_results(folder: Path) -> None:
    resultStore.RESULTS = folder
    stabilityMatrix.RESULTS = folder


def check_store(folder: Path) -> None:
    (folder / "results.json").write_text(json.dumps([{"name": "a", "v": 1}, {"name": "b", "v": 1}]))
    (folder / "results-x.json").write_text(json.dumps([{"name": "c", "v": 1}]))
    rows = resultStore.save_row(folder / "results-x.json", [{"name": "c", "v": 1}],
                                {"name": "a", "v": 2})
    assert json.loads((folder / "results.json").read_text()) == [{"name": "b", "v": 1}]
    assert json.loads((folder / "results-x.json").read_text()) == [{"name": "c", "v": 1},
                                                                   {"name": "a", "v": 2}]
    merged = sorted((r["name"], r["v"]) for r in resultStore.all_rows(rows))
    assert merged == [("a", 2), ("b", 1), ("c", 1)], merged
    (folder / "results-y.json").write_text(json.dumps([{"name": "c", "v": 3}]))
    try:
        resultStore.all_rows(rows)
    except SystemExit as refusal:
        assert "results-x.json" in str(refusal) and "results-y.json" in str(refusal), refusal
    else:
        raise AssertionError("a run in two results files was not refused")
    (folder / "results-y.json").unlink()


def check_shared_store(folder: Path) -> None:
    # Two matrices load one store, then save a row each: the second keeps the first's row.
    store = folder / "results-shared.json"
    store.write_text(json.dumps([{"name": "d", "v": 1}]))
    first = json.loads(store.read_text())
    second = json.loads(store.read_text())
    resultStore.save_row(store, first, {"name": "e", "v": 1})
    rows = resultStore.save_row(store, second, {"name": "f", "v": 1})
    names = sorted(r["name"] for r in json.loads(store.read_text()))
    assert names == ["d", "e", "f"], names
    assert sorted(r["name"] for r in rows) == ["d", "e", "f"], rows


def check_curve() -> None:
    # A linear difference over 5 s sampled at 2e-4 s: every 0.01 s from 0 to 5, exact to the
    # 5 significant digits kept.
    t = np.arange(0, 5.0 + 1e-9, 2e-4)
    heights = np.c_[t, 0.2 + 0.001 * t, 0.2 - 0.001 * t]
    times, differences = measureRun.sloshing_curve(heights)
    assert len(times) == 501 and times[0] == 0 and abs(times[-1] - 5) < 1e-9, (len(times), times[-1])
    expected = 0.002 * np.array(times)
    assert np.allclose(differences, expected, rtol=1e-4, atol=1e-12), differences[:3]


def check_rise_window() -> None:
    # falls to 1.0 by t = 2, rises to 1.5 by t = 4 (the largest rise), falls, rises by 0.2
    t = np.arange(8.0)
    e = np.array([2.0, 1.5, 1.0, 1.2, 1.5, 0.9, 1.1, 0.8])
    assert measureRun.largest_rise(e) == 0.5
    assert measureRun.largest_rise_window(t, e) == [2.0, 4.0]
    row = {"e_rise": 0.5, "e_rise_window": [2.0, 4.0]}
    assert stabilityMatrix.rise_window(row) == " (from 2 s over 2 s)"
    assert stabilityMatrix.rise_window({"e_rise": 0.0, "e_rise_window": [0.0, 0.0]}) == ""
    assert stabilityMatrix.rise_window({"e_rise": 0.5}) == ""  # a row measured before


def check_solver_over_top() -> None:
    # the summary's line, a stopped run's last progress line, and a log from before the split
    summary = ("Step 10  Time = 1  removed = 3 (2 over the top)\nRemoved     3 fluid particles that "
               "left the domain: 2 over the walls' top, 1 through a wall or the floor (9 fluid "
               "remain)\n")
    assert measureRun.solver_over_top(summary) == 2
    stopped = "Step 5  removed = 1 (0 over the top)\nStep 6  removed = 4 (3 over the top)\nError: ..."
    assert measureRun.solver_over_top(stopped) == 3
    assert measureRun.solver_over_top("Removed     3 fluid particles that left the domain "
                                           "(9 fluid remain)\n") is None


def check_run_name(folder: Path) -> None:
    # The finer spacing given by value is the --fine run: one row name and, for a generated
    # case, the --fine step (a second row beside the first was stored this way on 2026-12-22).
    assert (stabilityMatrix.run_name("damBreak", "current", False, 0.009733333)
            == stabilityMatrix.run_name("damBreak", "current", True) == "damBreak-current-fine")
    assert stabilityMatrix.run_name("damBreak", "current", False, 0.0146) == "damBreak-current"
    assert (stabilityMatrix.run_name("damBreak", "current", False, 0.0073, 0.01)
            == "damBreak-current-l00.0073-w0.01")
    steps = {}
    for name, fine, spacing in (("byValue", False, 0.0025), ("byFlag", True, None)):
        case = makeCase.make("sloshing", folder / name, fine, "current", spacing=spacing)
        steps[name] = [line for line in (case / "system" / "controlDict").read_text().splitlines()
                       if line.startswith("deltaT")]
    assert steps["byValue"] == steps["byFlag"] and steps["byFlag"][0].split()[1] == "0.0005", steps


def check_plot(folder: Path) -> None:
    row = {"name": "sloshing-x", "case": "sloshing", "ran": True, "schemes": "current",
           "spacing": 0.005, "period_theory": 0.742,
           "sloshing_curve": [[0.0, 0.01, 0.02], [0.02, 0.019, 0.018]]}
    work = folder / "no-run-folders"
    stabilityMatrix.sloshing_plot(work, [row])
    png = folder / "sloshing.png"
    assert png.is_file() and png.stat().st_size > 0, "sloshing.png not drawn from the rows"
    before = png.read_bytes()
    # A row measured before the curves were stored, and whose folder is gone: the plot stays.
    old = {key: value for key, value in row.items() if key != "sloshing_curve"}
    old["name"] = "sloshing-old"
    stabilityMatrix.sloshing_plot(work, [row, old])
    assert png.read_bytes() == before, "sloshing.png replaced by a plot without the old row"


def main() -> int:
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        use_results(folder)
        check_store(folder)
        check_shared_store(folder)
        check_curve()
        check_rise_window()
        check_solver_over_top()
        check_run_name(folder)
        check_plot(folder)
    print("resultStore: move, merge, refusal, curve, energy-rise window, over-the-top count and plot checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
