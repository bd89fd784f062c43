"""Exceptions raised by screwdyn."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["CacheWarning", "NumericsWarning", "ScrewdynWarning", "SolverError"]


class SolverError(RuntimeError):
    """An integration or nonlinear solve failed.

    Attributes
    ----------
    time : float
        Simulated time (s) at which the solver gave up; NaN for a solve that is not a run in
        time (the chamber model's cyclic steady state).
    state : numpy.ndarray
        The state at that time: ``[x, y, z, theta, phi, vx, vy, vz, vtheta, vphi]`` (SI).
    reason : str
        Why it failed, in words.
    partial : object or None
        The results computed up to ``time`` (a :class:`screwdyn.Run`), when available.
    """

    def __init__(self, reason: str, time: float = float("nan"), state: Any = None,
                 partial: Any = None) -> None:
        self.reason = reason
        self.time = float(time)
        self.state = np.asarray(state if state is not None else [], dtype=float)
        self.partial = partial
        at = "" if np.isnan(self.time) else f" at t = {self.time:.9g} s"  # (none: not a run)
        super().__init__(f"solver failed{at}: {reason}")


class ScrewdynWarning(UserWarning):
    """Base class of screwdyn's warnings (the command line prints them as one line each)."""


class NumericsWarning(ScrewdynWarning):
    """A result depends on the numerics more than the user may expect (step, record length)."""


class CacheWarning(ScrewdynWarning):
    """A saved result could not be reused (damaged, changed input); it is recomputed."""
