"""Presets of the seed paper's working case (Tables 1-3), converted once to SI.

Every choice the paper leaves open is a keyword with the default documented here and in
``docs/theory.md``.
"""

from __future__ import annotations

import numpy as np

from .bearings import nu205, qj205
from .rotor import PulseLoad, Rotor, RotorSystem

__all__ = [
    "PAPER1997_IMPULSE",
    "nu205",
    "paper1997_impulse",
    "paper1997_rotor",
    "paper1997_system",
    "qj205",
]

_MM = 1e-3
_RPM = 2.0 * np.pi / 60.0

#: Table 3: [Fx, Fy, Fz, Mx, My] (N, N m) at the rotor centre of the suction plane.
PAPER1997_IMPULSE = np.array([-612.24, 101.03, 255.80, 6.77, 41.67])


def paper1997_rotor() -> Rotor:
    """Table 2: the male rotor, 2.138 kg, I = 4.41e-4 kg m^2, Iz = 1.0e-5 kg m^2."""
    return Rotor(mass=2.138, inertia=0.000441, polar_inertia=0.000010)


def paper1997_system(speed_rpm: float = 3600.0, radial_clearance: float = 0.0,
                     four_point: bool = True) -> RotorSystem:
    """The paper's male rotor on two NU205 and one QJ205 (Tables 1-2, Figure 8), 3600 rpm.

    Supports (m from the CG, suction side positive): suction roller +79.5 mm, discharge roller
    -72 mm, four-point ball bearing -87 mm (Table 2; the ball bearing sits at the discharge
    end, beyond the discharge roller bearing, as in Figure 8).  External loads act at the
    suction-plane centre, half the 96 mm rotor length from the CG: +48 mm.

    Parameters
    ----------
    speed_rpm : float
        Rotor speed in rpm (converted to rad/s here, once).
    radial_clearance : float
        Radial clearance (m) of all three bearings; the paper does not state it.
    four_point : bool
        QJ205 with two opposed contact sets (default) or the paper's single set.
    """
    rb = nu205(radial_clearance=radial_clearance)
    bb = qj205(radial_clearance=radial_clearance, four_point=four_point)
    return RotorSystem(paper1997_rotor(), speed=speed_rpm * _RPM,
                       supports=[(rb, 79.5 * _MM), (rb, -72.0 * _MM), (bb, -87.0 * _MM)],
                       load_position=48.0 * _MM,
                       names=["suction roller NU205", "discharge roller NU205",
                              "ball QJ205"])


def paper1997_impulse(duration: float = 3e-6) -> PulseLoad:
    """Table 3 as a rectangular pulse at the suction-plane centre.

    The paper calls the Table 3 loads "impulse excitations" without stating their time shape;
    screwdyn applies them as a rectangular pulse of ``duration`` seconds (default 3 us,
    i.e. three steps of the paper's 1 us integration) from t = 0.  The dominant frequencies of
    the free response depend on the pulse because Hertzian contacts stiffen with load; see
    docs/theory.md for the scan that motivates 3 us.
    """
    return PulseLoad(PAPER1997_IMPULSE, duration=duration)
