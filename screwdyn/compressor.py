"""Compressor: chambers, volume and pressure over the cycle, compression loads."""

from __future__ import annotations

__all__: list[str] = []
