# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes that never leave half a file: the text or figure goes to a hidden temporary file
beside the target, which is then renamed over it (a rename within one folder is atomic on
POSIX). A reader sees the old file or the new one; a write that fails leaves the old one.

    import atomicWrite
    atomicWrite.write_text(path, text)
    atomicWrite.save_figure(figure, path, dpi=150)   # the format from path's suffix
    atomicWrite.write_plot(figure, path)             # laid out, saved at 150 dpi, "Wrote path"
"""
from __future__ import annotations

import os
from pathlib import Path


def _partial(path: Path) -> Path:
    return path.with_name(f".{path.name}.tmp{os.getpid()}")


def write_text(path, text: str) -> None:
    path = Path(path)
    partial = _partial(path)
    partial.write_text(text)
    os.replace(partial, path)


def save_figure(figure, path, **options) -> None:
    """figure.savefig(path, **options) through a temporary file; the format is path's suffix
    (png when it has none) unless options name one."""
    path = Path(path)
    options.setdefault("format", path.suffix.lstrip(".") or "png")
    partial = _partial(path)
    figure.savefig(partial, **options)
    os.replace(partial, path)


def write_plot(figure, path) -> None:
    """A tutorial's plot: figure laid out tightly, saved through save_figure at 150 dpi, and
    "Wrote <path>" printed for the tutorial's log."""
    figure.tight_layout()
    save_figure(figure, path, dpi=150)
    print(f"Wrote {path}")
