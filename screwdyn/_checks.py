"""Argument checks shared by the Python wrappers: errors name the argument and the value."""

from __future__ import annotations

from typing import Any

import numpy as np


def integer(value: Any, name: str, minimum: int | None = None) -> int:
    """``value`` as an int; a float, bool, string or other type is a TypeError (no silent
    truncation of 5.9 to 5), a value below ``minimum`` a ValueError."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    v = int(value)
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {v}")
    return v


def real_array(value: Any, name: str) -> np.ndarray:
    """``value`` as a float64 array; complex, text and object input is a TypeError and a
    ragged nesting a ValueError, both naming the argument."""
    try:
        raw = np.asarray(value)
    except ValueError as exc:  # ragged nesting
        raise ValueError(f"{name} must be a rectangular array of numbers: {exc}") from exc
    if raw.dtype.kind not in "biuf":
        raise TypeError(f"{name} must be real numbers, got an array of dtype {raw.dtype}")
    return raw.astype(float)
