# SPDX-License-Identifier: GPL-3.0-or-later
"""The first sloshing mode of a rectangular tank: its period by linear theory, and the period
and decay rate of a simulated one by fitting a damped cosine.

Linear theory, the dispersion relation of standing gravity waves on water of depth h:
    omega^2 = g k tanh(k h),  k = pi / L,  T = 2 pi / omega
for a tank of length L filled to depth h. Particles stand for cells of side l0, so a tank
whose first wall layers lie at x = 0 and x = L holds water over L - l0 (validation/stability/
README.md, "Linear theory of the sloshing period").
"""
from __future__ import annotations

import math

import numpy as np

G = 9.8  # m/s^2, as the tutorials' constant/g


def linear_period(length: float, depth: float, g: float = G) -> float:
    """Period of the first mode, s, for water length m long and depth m deep."""
    k = math.pi / length
    return 2 * math.pi / math.sqrt(g * k * math.tanh(k * depth))


def fit_damped_cosine(t: np.ndarray, signal: np.ndarray, guess: float) -> tuple[float, float, float]:
    """Period, decay rate and RMS misfit of the damped oscillation
        s(t) = exp(-delta t) (A cos(2 pi t / T) + B sin(2 pi t / T)) + C
    fitted to signal by least squares: A, B, C linear, (T, delta) on a grid between 0.5 and 2
    times the guess, refined once. Zero crossings would count the step-to-step noise of the
    coarse surface as periods; the fit does not."""
    grid = np.linspace(t[0], t[-1], 2000)
    s = np.interp(grid, t, signal)

    def misfit(T, delta):
        return float(np.sqrt(np.mean((damped_cosine(grid, s, T, delta) - s) ** 2)))

    best = (math.inf, guess, 0.0)
    for T in np.linspace(0.5 * guess, 2 * guess, 151):
        for delta in np.linspace(0, 5, 26):
            best = min(best, (misfit(T, delta), T, delta))
    _, T0, d0 = best
    for T in np.linspace(T0 - 0.01 * guess, T0 + 0.01 * guess, 41):
        for delta in np.linspace(max(0, d0 - 0.2), d0 + 0.2, 21):
            best = min(best, (misfit(T, delta), T, delta))
    return best[1], best[2], best[0]


def damped_cosine(t: np.ndarray, signal: np.ndarray, T: float, delta: float) -> np.ndarray:
    """The least-squares damped cosine of period T and decay rate delta through signal(t)."""
    e = np.exp(-delta * (t - t[0]))
    basis = np.stack([e * np.cos(2 * np.pi * t / T), e * np.sin(2 * np.pi * t / T),
                      np.ones_like(t)], axis=1)
    coefficients, *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return basis @ coefficients
