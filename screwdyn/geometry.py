"""Rotor geometry: profiles, generated rotor pairs and the interlobe seal line."""

from __future__ import annotations

__all__: list[str] = []
