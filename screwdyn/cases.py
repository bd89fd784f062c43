"""Presets of the seed paper's working case (Tables 1-3), converted once to SI."""

from __future__ import annotations

from .bearings import nu205, qj205

__all__ = ["nu205", "qj205"]
