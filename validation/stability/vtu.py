# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads the particles.vtu files mpsFoam writes (VTK XML, raw appended data, no compression)
into numpy arrays, without VTK: {array name: array}, with "position" for the points.

Example:
    import vtu
    p = vtu.read("case/1/particles.vtu")
    fluid = p["type"] == 0
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

TYPES = {"Float32": np.float32, "Float64": np.float64, "Int8": np.int8, "UInt8": np.uint8,
         "Int32": np.int32, "UInt32": np.uint32, "Int64": np.int64, "UInt64": np.uint64}


def read(path) -> dict[str, np.ndarray]:
    data = Path(path).read_bytes()
    start = data.index(b"<AppendedData")
    body = data.index(b"_", start) + 1
    head = data[:start].decode("latin-1")
    header = np.uint64 if 'header_type="UInt64"' in head else np.uint32
    size = np.dtype(header).itemsize
    arrays = {}
    for match in re.finditer(r"<(?:DataArray)([^>]*)>", head):
        attributes = dict(re.findall(r'(\w+)="([^"]*)"', match.group(1)))
        if attributes.get("format") != "appended":
            continue
        offset = body + int(attributes["offset"])
        count = int(np.frombuffer(data, header, 1, offset)[0])
        values = np.frombuffer(data, TYPES[attributes["type"]], count // np.dtype(
            TYPES[attributes["type"]]).itemsize, offset + size)
        components = int(attributes.get("NumberOfComponents", 1))
        name = attributes.get("Name", "")
        arrays[name or "position"] = values.reshape(-1, components) if components > 1 else values
    # The points' array is the one inside <Points>.
    points = re.search(r"<Points>\s*<DataArray([^>]*)>", head)
    if points:
        name = dict(re.findall(r'(\w+)="([^"]*)"', points.group(1))).get("Name", "")
        arrays["position"] = arrays.pop(name) if name in arrays else arrays.get("position")
    return arrays
