#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What a run's particles.vtu files say about its particles, for measureRun.py: the still
tank's drift, and where each lost particle left (over the top of a wall or through one; the
definitions are in measureRun.py's docstring, "drift" and "lost over top")."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import vtu


def time_folders(case: Path) -> list[Path]:
    folders = [p for p in case.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)
               and (p / "particles.vtu").exists()]
    return sorted(folders, key=lambda p: float(p.name))


def drift(case: Path, l0: float) -> tuple[float, float]:
    folders = time_folders(case)
    first, last = vtu.read(folders[0] / "particles.vtu"), vtu.read(folders[-1] / "particles.vtu")
    start = {i: x for i, x, kind in zip(first["id"], first["position"], first["type"]) if kind == 0}
    moved = np.array([np.linalg.norm(x - start[i]) / l0 for i, x, kind in
                      zip(last["id"], last["position"], last["type"]) if kind == 0 and i in start])
    return float(moved.max()), float(np.median(moved))


def gravity(case: Path) -> np.ndarray:
    """g of constant/g, m/s^2"""
    g = np.zeros(3)
    text = (case / "constant" / "g").read_text()
    g[:] = [float(v) for v in re.search(r"\[([^\]]*)\]", text).group(1).split(",")][:3]
    return g


def up_axis(g: np.ndarray) -> tuple[int, float]:
    """(the axis along g, +1 if up is along +axis else -1)"""
    up = int(np.argmax(np.abs(g)))
    return up, float(-np.sign(g[up]))


HISTORY = 20  # writes of a lost particle's path that lost_split() looks back over


def lost_split(case: Path, folders: list[Path]) -> list[dict]:
    """Each fluid particle that disappears between two consecutive particles.vtu writes: its
    id, its last written state, where its path entered a wall's footprint and at what height
    against the walls' top, and whether that was over the top (measureRun.py's docstring,
    "lost over top")."""
    first = vtu.read(folders[0] / "particles.vtu")
    dimension = int(first["dimension"][0]) if "dimension" in first else 3
    g = gravity(case)
    up, sign = up_axis(g)
    side = [d for d in range(dimension) if d != up]
    solid = first["type"] != 0
    wall = first["type"] == 1
    top = (first["position"][solid][:, up].max() if sign > 0
           else first["position"][solid][:, up].min())
    inner_low, inner_high = first["position"][wall].min(0), first["position"][wall].max(0)

    def inside(x):  # (n, 3) -> within the first wall layer's planes, across gravity
        ok = np.ones(len(x), bool)
        for d in side:
            ok &= (x[:, d] > inner_low[d]) & (x[:, d] < inner_high[d])
        return ok

    def fluid_state(snapshot):
        fluid = snapshot["type"] == 0
        order = np.argsort(snapshot["id"][fluid])
        return (snapshot["id"][fluid][order], snapshot["position"][fluid][order].astype(float),
                snapshot["velocity"][fluid][order].astype(float))

    history = [(float(folders[0].name), *fluid_state(first))]
    lost = []
    for folder in folders[1:]:
        now = float(folder.name)
        state = fluid_state(vtu.read(folder / "particles.vtu"))
        last_time, ids, positions, velocities = history[-1]
        for i in np.setdiff1d(ids, state[0]):
            k = int(np.searchsorted(ids, i))
            x, v = positions[k], velocities[k]
            # its written path (oldest first), then the gravity-only path over the write gap
            path = []
            for t, hid, hx, _ in history:
                j = int(np.searchsorted(hid, i))
                if j < len(hid) and hid[j] == i:
                    path.append(hx[j])
            s = np.linspace(0, now - last_time, 101)[1:, None]
            path = np.vstack([np.array(path), x + v * s + 0.5 * g * s * s])
            within = inside(path)
            entry, plane_name = None, None
            for j in range(len(path) - 1, 0, -1):  # the last step from inside to outside
                if within[j - 1] and not within[j]:
                    a, b = path[j - 1], path[j]
                    fractions = []
                    for d in side:
                        for plane, end in ((inner_low[d], "-"), (inner_high[d], "+")):
                            if (a[d] - plane) * (b[d] - plane) < 0:
                                fractions.append(((plane - a[d]) / (b[d] - a[d]), "xyz"[d] + end))
                    f, plane_name = min(fractions) if fractions else (1.0, None)
                    entry = float(sign * (a[up] + f * (b[up] - a[up]) - top))
                    break
            if entry is None and not within.any():  # in a wall's footprint all along
                entry = float(sign * (path[0, up] - top))
            lost.append({"id": int(i), "last_time": last_time, "gone_by": now,
                         "position": [float(c) for c in x], "velocity": [float(c) for c in v],
                         "last_above_top": float(sign * (x[up] - top)),
                         "entry_above_top": entry, "entry_wall": plane_name,
                         "over_top": entry is not None and entry > 0})
        history = (history + [(now, *state)])[-HISTORY:]
    return lost
