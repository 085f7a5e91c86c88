#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The stability study's measured rows: results/results*.json, one file per matrix run at the
same time (--store), merged for the table. A run lives in one file only."""
from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "damBreak"))  # atomicWrite
import atomicWrite  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"


def all_rows(rows: list[dict]) -> list[dict]:
    """rows, with those of the other results*.json files (a row of rows wins over its own
    file's older copy). A run is in one file only (save_row moves it); one found in two stops
    the report, since which of the two the table showed would depend on --store."""
    merged, source = {}, {}
    for path in sorted(RESULTS.glob("results*.json")):
        for r in json.loads(path.read_text()):
            if r["name"] in source:
                raise SystemExit(f"stabilityMatrix.py: run {r['name']} is in both "
                                 f"{source[r['name']]} and {path}: remove one of them")
            source[r["name"]] = path
            merged[r["name"]] = r
    merged.update({r["name"]: r for r in rows})
    return list(merged.values())


def save_row(store: Path, rows: list[dict], row: dict) -> list[dict]:
    """rows with row in place of any run of its name, written to store; a run of that name in
    another results*.json is taken out of it (the run moves to store). The store is read again
    first: another matrix on the same --store may have saved rows since this one loaded it,
    and writing the rows loaded then would drop them."""
    saved = json.loads(store.read_text()) if store.exists() else []
    held = {r["name"] for r in rows}
    rows = [r for r in rows + [r for r in saved if r["name"] not in held]
            if r["name"] != row["name"]] + [row]
    atomicWrite.write_text(store, json.dumps(rows, indent=1))
    for path in sorted(RESULTS.glob("results*.json")):
        if path.resolve() == store.resolve():
            continue
        other = json.loads(path.read_text())
        kept = [r for r in other if r["name"] != row["name"]]
        if len(kept) != len(other):
            atomicWrite.write_text(path, json.dumps(kept, indent=1))
            print(f"  {row['name']} moved from {path.name} to {store.name}", flush=True)
    return rows
