# SPDX-License-Identifier: GPL-3.0-or-later
"""Running a variant of tutorials/damBreak from a script: copy, edit dictionary keys, run.

The tutorial is copied (system/, constant/ only), keys are set line by line so the comments of
the dictionaries survive, then mpsParticleGen and mpsFoam run with their logs in the copy.
mpsFoam's closing summary gives the cost:
    Wall time   67.29 s (67.3 wall s per simulated s)
    Throughput  9.12e+05 particle-steps/s (38640 particles)

Example:
    import damBreakRun
    case = damBreakRun.prepare("run/L20", {"particleGenDict": {"spacing": 0.0073}})
    cost = damBreakRun.run(case)           # {'wall_time': ..., 'throughput': ..., ...}
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import atomicWrite

ROOT = Path(__file__).resolve().parents[2]
TUTORIAL = ROOT / "tutorials" / "damBreak"


class RunError(Exception):
    """A failed application run, with the log to read."""


def set_key(path: Path, dotted: str, value) -> None:
    """Sets `a: v` or `a.b: v` (a key under a map) in a YAML file, keeping comments."""
    lines = path.read_text().splitlines()
    parts = dotted.split(".")
    text = value if isinstance(value, str) else (f"{value:.10g}" if isinstance(value, float)
                                                 else str(value))
    start, indent = 0, ""
    for depth, key in enumerate(parts):
        pattern = re.compile(rf"^({indent}\s*)({re.escape(key)}):(\s*)([^#]*?)(\s*#.*)?$")
        for number in range(start, len(lines)):
            match = pattern.match(lines[number])
            if match and (depth == 0) == (match.group(1) == ""):
                if depth == len(parts) - 1:
                    comment = "  # set by damBreakRun.py" if match.group(5) else ""
                    lines[number] = f"{match.group(1)}{key}: {text}{comment}"
                    atomicWrite.write_text(path, "\n".join(lines) + "\n")
                    return
                start, indent = number + 1, match.group(1) + " "
                break
        else:
            break
    if len(parts) == 1:
        atomicWrite.write_text(path, "\n".join(lines) + f"\n{dotted}: {text}\n")
        return
    raise KeyError(f"{path}: no key '{dotted}' to set")


def get_number(path: Path, key: str) -> float:
    """The number of a top-level `key: value` line of a YAML file. KeyError if the key is not
    there, ValueError naming the file and line if its value is not a number."""
    path = Path(path)
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        match = re.match(rf"{re.escape(key)}:\s*([^#\s]+)", line)
        if match:
            try:
                return float(match.group(1))
            except ValueError:
                raise ValueError(f"{path}:{number}: {key} '{match.group(1)}' is not a "
                                 "number") from None
    raise KeyError(f"{path}: no '{key}:' key")


def remove_key(path: Path, key: str) -> None:
    """Drops a top-level `key:` line (e.g. maxCo, for a fixed time step) with the indented
    lines of its block, if it has one (e.g. shifting)."""
    kept, inside = [], False
    for line in path.read_text().splitlines():
        if re.match(rf"^{re.escape(key)}:", line):
            inside = True
            continue
        if inside and (line.startswith((" ", "\t")) or not line.strip()):
            continue
        inside = False
        kept.append(line)
    atomicWrite.write_text(path, "\n".join(kept) + "\n")


def prepare(case: Path, edits: dict[str, dict[str, object]], remove: dict[str, list[str]] = {},
            tutorial: Path = TUTORIAL) -> Path:
    """A fresh copy of the tutorial at case with edits {dictionary: {dotted key: value}}."""
    case = Path(case)
    if case.exists():
        shutil.rmtree(case)
    case.mkdir(parents=True)
    for folder in ("system", "constant"):
        shutil.copytree(tutorial / folder, case / folder)
    for name, keys in edits.items():
        for key, value in keys.items():
            set_key(case / "system" / name, key, value)
    for name, keys in remove.items():
        for key in keys:
            remove_key(case / "system" / name, key)
    return case


def binary(name: str) -> str:
    build = Path(os.environ.get("MPS_BUILD_DIR", ROOT / "build"))
    candidate = build / "bin" / name
    return str(candidate) if candidate.is_file() else name


def run(case: Path, threads: int = 1) -> dict[str, float]:
    """mpsParticleGen then mpsFoam in case (logs log.<app>); the summary's cost figures."""
    case = Path(case)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="PASSIVE")
    for app in ("mpsParticleGen", "mpsFoam"):
        log = case / f"log.{app}"
        with log.open("w") as stream:
            status = subprocess.run([binary(app), "-case", str(case)], stdout=stream,
                                    stderr=subprocess.STDOUT, env=env).returncode
        if status != 0:
            raise RunError(f"{app} failed in {case} (status {status}): see {log}")
    return read_cost(case / "log.mpsFoam")


def read_cost(log: Path) -> dict[str, float]:
    """Wall time, throughput, steps and particles from the summary of an mpsFoam log."""
    text = Path(log).read_text()
    patterns = {
        "wall_time": r"^Wall time\s+([0-9.eE+-]+) s",
        "throughput": r"^Throughput\s+([0-9.eE+-]+) particle-steps/s",
        "particles": r"^Throughput.*\((\d+) particles\)",
        "steps": r"^Steps\s+(\d+)",
    }
    cost = {}
    for name, pattern in patterns.items():
        match = re.search(pattern, text, re.MULTILINE)
        if not match:
            raise RunError(f"{log}: no '{pattern}' line (did mpsFoam finish?)")
        cost[name] = float(match.group(1))
    return cost
