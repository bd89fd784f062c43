"""Presets of the seed paper's working case (Tables 1-3), converted once to SI."""

from __future__ import annotations

from .bearings import nu205, qj205

__all__ = ["nu205", "qj205"]


# --------------------------------------------------------------------------------------------
# Geometry and compression loads of the paper's working case (section 2).  The paper gives the
# lobe combination 6/7, L = 96 mm, male wrap 3.7385 rad, ports 427/488 deg and 310/1048 kPa but
# not the profile or diameters: we use the generated symmetric circular profile with a centre
# distance of 36 mm (male outer diameter 43.7 mm, female 38.8 mm), chosen so that the mean
# male loads are of the size of the paper's Table 3 (docs/loads.md).  The polytropic index is
# not given either: 1.4.
import numpy as _np  # noqa: E402

from . import geometry as _geometry  # noqa: E402
from .compressor import Compressor as _Compressor  # noqa: E402

PAPER1997_CENTER_DISTANCE = 36e-3
PAPER1997_LENGTH = 96e-3
PAPER1997_WRAP = 3.7385


def paper1997_rotors(points_per_lobe: int = 2000) -> tuple[_geometry.Profile, _geometry.Profile]:
    """The 6/7 rotor pair of the paper's working case (generated; diameters documented above)."""
    return _geometry.generate_rotors(6, 7, PAPER1997_CENTER_DISTANCE,
                                     points_per_lobe=points_per_lobe)


def paper1997_compressor(points_per_lobe: int = 2000, polytropic_index: float = 1.4) -> _Compressor:
    """The paper's working case: 6/7, L = 96 mm, wrap 3.7385 rad, ports 427/488 deg, 310 kPa to
    1048 kPa (an under-compression case)."""
    male, female = paper1997_rotors(points_per_lobe)
    return _Compressor(male=male, female=female, center_distance=PAPER1997_CENTER_DISTANCE,
                       length=PAPER1997_LENGTH, wrap_angle=PAPER1997_WRAP,
                       suction_close=float(_np.radians(427.0)),
                       discharge_open=float(_np.radians(488.0)),
                       p_suction=310e3, p_discharge=1048e3, polytropic_index=polytropic_index)


__all__ += ["paper1997_compressor", "paper1997_rotors"]
