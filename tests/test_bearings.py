"""Bearing models (paper eqs 20-39).  Each test names its oracle."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import screwdyn
from screwdyn import bearings


def test_nu205_deflection_constant_closed_form() -> None:
    # Oracle: eqs (22)-(23) by hand, Ki = Ko = 7.86e4 l^(8/9) N/mm^(10/9), K = Ki / 2^(10/9).
    b = bearings.nu205()
    k_mm = 7.86e4 * 6.5 ** (8 / 9) / 2 ** (10 / 9)
    assert_allclose(b.deflection_constant, k_mm * 1e3 ** (10 / 9), rtol=1e-12)
    assert b.exponent == pytest.approx(10 / 9)


def test_bad_roller_input_names_argument() -> None:
    with pytest.raises(ValueError, match="roller_diameter"):
        screwdyn.RollerBearing(n_rollers=12, roller_diameter=-1e-3, effective_length=6.5e-3,
                               pitch_diameter=39e-3)
    with pytest.raises(ValueError, match="at least 3"):
        screwdyn.RollerBearing(n_rollers=2, roller_diameter=6.5e-3, effective_length=6.5e-3,
                               pitch_diameter=39e-3)
    with pytest.raises(ValueError, match="inner_groove_radius"):
        screwdyn.BallBearing(n_balls=13, ball_diameter=7.94e-3, pitch_diameter=38.98e-3,
                             inner_groove_radius=3e-3, outer_groove_radius=4.015e-3,
                             contact_angle=np.radians(35))


def test_zero_displacement_zero_clearance_gives_zero_load() -> None:
    # Oracle: eq (24)/(37) -- no deflection, no load.
    for b in (bearings.nu205(), bearings.qj205(), bearings.qj205(four_point=False)):
        assert_allclose(b.loads(np.zeros(5)), np.zeros(5), atol=0.0)
