"""A small text progress bar on stderr, silent when stderr is not a terminal or on --quiet."""

from __future__ import annotations

import math
import sys
import time
from typing import Any, TextIO

__all__ = ["ProgressBar"]


class ProgressBar:
    """Progress bar drawn on one line of a stream (stderr by default).

    Parameters
    ----------
    label : str
        Text shown before the bar.
    enabled : bool or None
        ``None`` (default): draw only when the stream is a terminal.  ``False``: never draw.
    stream : file-like or None
        Where to draw; ``sys.stderr`` when None.
    width : int
        Characters of the bar itself.
    min_interval : float
        Seconds between redraws (the final state is always drawn).

    Notes
    -----
    An instance is callable with a fraction in [0, 1], so it can be passed as the ``progress``
    callback of :meth:`screwdyn.RotorSystem.simulate`.  Use it as a context manager to end
    the line when done.
    """

    def __init__(self, label: str = "", *, enabled: bool | None = None,
                 stream: TextIO | None = None, width: int = 30,
                 min_interval: float = 0.1) -> None:
        self.stream: TextIO = stream if stream is not None else sys.stderr
        if enabled is None:
            isatty = getattr(self.stream, "isatty", None)
            enabled = bool(isatty()) if callable(isatty) else False
        if not isinstance(width, int) or width < 1:
            raise ValueError(f"width: expected a positive integer, got {width!r}")
        self.enabled = bool(enabled)
        self.label = str(label)
        self.width = width
        self.min_interval = float(min_interval)
        self.fraction = 0.0
        self._start = time.monotonic()
        self._last = -math.inf
        self._drawn = False

    def __call__(self, fraction: float, text: str = "") -> None:
        """Set progress to ``fraction`` (clipped to [0, 1]) and redraw if due."""
        f = float(fraction)
        if not math.isfinite(f):
            return
        self.fraction = min(1.0, max(0.0, f))
        if not self.enabled:
            return
        now = time.monotonic()
        if self.fraction < 1.0 and now - self._last < self.min_interval:
            return
        self._last = now
        self._draw(now, text)

    def render(self, text: str = "", now: float | None = None) -> str:
        """The line that would be drawn for the current state."""
        now = time.monotonic() if now is None else now
        filled = int(round(self.fraction * self.width))
        bar = "#" * filled + "-" * (self.width - filled)
        elapsed = now - self._start
        eta = ""
        if 0.0 < self.fraction < 1.0:
            eta = f" eta {elapsed * (1.0 - self.fraction) / self.fraction:5.0f} s"
        label = f"{self.label} " if self.label else ""
        extra = f" {text}" if text else ""
        return f"{label}[{bar}] {100.0 * self.fraction:5.1f}% {elapsed:5.0f} s{eta}{extra}"

    def _draw(self, now: float, text: str) -> None:
        self.stream.write("\r" + self.render(text, now) + "\x1b[K")
        self.stream.flush()
        self._drawn = True

    def close(self) -> None:
        """End the bar's line (if anything was drawn)."""
        if self.enabled and self._drawn:
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
