"""Rack-generated sealing profiles, ports from a volume ratio, loads on the rack family.

Each test names its oracle and what it shares with the code under test.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

import screwdyn

sys.path.insert(0, str(Path(__file__).resolve().parent))
import slice_oracle  # noqa: E402

COMBOS = [(3, 4), (3, 5), (4, 5), (4, 6), (5, 6), (5, 7), (6, 7), (6, 8)]


def _radial_gap(own: screwdyn.Profile, other: screwdyn.Profile, centre_other: float,
                rot_own: float, rot_other: float) -> np.ndarray:
    """Radial gap (m) of every point of `own` (centre at x = 0 when centre_other = A, or at
    x = A when centre_other = -A) to the body of `other`: numpy only, polar interpolation."""
    nl = own.lobes
    th = (np.asarray(own.theta)[None, :] + 2 * np.pi / nl * np.arange(nl)[:, None]).ravel()
    r = np.tile(np.asarray(own.radius), nl)
    x = r * np.cos(th + rot_own) - centre_other
    y = r * np.sin(th + rot_own)
    ang = np.arctan2(y, x) - rot_other
    pitch = 2 * np.pi / other.lobes
    t = np.r_[other.theta, other.theta[0] + pitch]
    rr = np.r_[other.radius, other.radius[0]]
    u = np.mod(ang - t[0], pitch) + t[0]
    return np.hypot(x, y) - np.interp(u, t, rr)


def _overlay(male: screwdyn.Profile, female: screwdyn.Profile, a: float,
             n_rot: int = 61) -> tuple[np.ndarray, np.ndarray]:
    """Per male angle over one male pitch: (smallest gap, largest penetration), m."""
    ratio = male.lobes / female.lobes
    gaps, pens = [], []
    for rho in np.linspace(0, 2 * np.pi / male.lobes, n_rot):
        g = np.r_[_radial_gap(male, female, a, rho, -ratio * rho),
                  _radial_gap(female, male, -a, -ratio * rho, rho)]
        gaps.append(g.min())
        pens.append(-g.min())
    return np.array(gaps), np.array(pens)


@pytest.mark.parametrize("lobes", COMBOS)
@pytest.mark.parametrize("a", [0.02, 0.0765, 0.4])
def test_rack_pairs_touch_at_every_angle_without_interference(lobes, a) -> None:
    # Oracle 1: the engine's conjugacy check (penetration of every table point into the other
    # body over 240 angles, meshing-condition contact gaps) -- shares the profile tables.
    # Oracle 2: an independent numpy overlay in the transverse plane (radial gap of every
    # point of each rotor to the other body by polar interpolation, 61 angles over a male
    # pitch): the pair touches (smallest gap at discretisation level) at EVERY angle and never
    # interpenetrates; it shares only the tables.  Discretisation level at 600 points/lobe:
    # chord sag of the tables, 1e-6 to 3e-6 of A.
    nm, nf = lobes
    male, female = screwdyn.generate_rotors(nm, nf, a, family="rack", points_per_lobe=600)
    c = screwdyn.conjugacy_check(male, female, a, n_rot=240)
    assert c["contact_fraction"] == 1.0
    assert c["max_interference"] < 1e-5 * a
    assert c["max_contact_gap"] < 1e-5 * a
    gap, _ = _overlay(male, female, a)
    assert np.all(np.abs(gap) < 1e-5 * a), np.abs(gap).max() / a


def test_overlay_oracle_sees_the_circular_family_lose_contact() -> None:
    # Oracle: the same overlay on the symmetric circular family (issue #12 measured gaps of
    # 52-382 um on main): it must report a gap far above discretisation level somewhere in
    # the pitch, so the test above can fail.
    a = 0.0765
    male, female = screwdyn.generate_rotors(5, 6, a, points_per_lobe=600)
    gap, _ = _overlay(male, female, a)
    assert gap.max() > 1e-3 * a


def test_rack_overlay_converges_second_order() -> None:
    # Oracle: convergence order -- the tables are exact envelope points, so the residual
    # gap/penetration of the overlay is chord sag, O(h^2): doubling points/lobe quarters it.
    a = 0.0765
    res = []
    for n in (300, 600, 1200):
        male, female = screwdyn.generate_rotors(5, 6, a, family="rack", points_per_lobe=n)
        res.append(np.abs(_overlay(male, female, a, n_rot=31)[0]).max())
    assert res[2] < res[1] < res[0]
    assert res[0] / res[2] > 8.0, res


def test_rack_seal_angles_exact_vs_meshing_condition() -> None:
    # Oracle: two routes to the seal angles -- the rack's own (s / r_m from the rack's normal
    # through the pitch point, exact) against the engine's meshing condition on the polar
    # tables (eq 14 derivatives); they share only the tables and agree to the O(h) of eq 14.
    a = 0.0765
    errs = []
    for n in (400, 1600):
        d = screwdyn.rack_pair(5, 6, a, points_per_lobe=n)
        s = screwdyn.seal_line(d["male"], d["female"], a)
        assert np.all(np.isfinite(s.male_angle)) and np.all(np.isfinite(s.female_angle))
        errs.append(max(np.abs(s.male_angle - d["male_seal"]).max(),
                        np.abs(s.female_angle - d["female_seal"]).max()))
    assert errs[0] < 3e-3 and errs[1] < errs[0] / 2.5, errs


def test_rack_geometry_closed_form() -> None:
    # Oracle: closed form of the construction -- tip radii r_m + h_1 and r_f + h_2, root radii
    # r_m - h_2 and r_f - h_1 (rack tip and root on the two pitch circles' tangent line).
    a, nm, nf = 0.0765, 5, 6
    d = screwdyn.rack_pair(nm, nf, a, points_per_lobe=2000)
    q = d["parameters"]
    rm, rf = a * nm / (nm + nf), a * nf / (nm + nf)
    assert_allclose(d["pitch"], 2 * np.pi * a / (nm + nf), rtol=1e-14)
    assert_allclose(q["male_addendum"], 0.30 * d["pitch"], rtol=1e-14)
    assert_allclose(d["male"].max_radius, rm + q["male_addendum"], rtol=1e-12)
    assert_allclose(d["female"].max_radius, rf + q["female_addendum"], rtol=1e-12)
    assert_allclose(d["male"].min_radius, rm - q["female_addendum"], rtol=1e-9)
    assert_allclose(d["female"].min_radius, rf - q["male_addendum"], rtol=1e-9)
    # the default family of generate_rotors is still the circular one
    m2, _ = screwdyn.generate_rotors(nm, nf, a, points_per_lobe=200)
    assert m2.min_radius == pytest.approx(rm, rel=1e-12)


def test_asymmetric_variant_is_asymmetric_and_sealing() -> None:
    # Oracle: mirror symmetry -- the symmetric rack gives a male lobe symmetric about its tip
    # axis (R(theta) = R(-theta)), the asymmetric one does not; both pass the overlay oracle.
    a = 0.0765
    for fam, symmetric in (("rack", True), ("rack-asymmetric", False)):
        d = screwdyn.rack_pair(5, 6, a, asymmetric=not symmetric, points_per_lobe=800)
        male = d["male"]
        th = np.linspace(-0.3, 0.3, 41)
        diff = np.abs(male.radius_at(th) - male.radius_at(-th)).max()
        assert (diff < 1e-9 * a) if symmetric else (diff > 1e-3 * a), (fam, diff)
        assert (d["leading_flank_angle"] == d["trailing_flank_angle"]) == symmetric
        gap, _ = _overlay(male, d["female"], a, n_rot=31)
        assert np.abs(gap).max() < 1e-5 * a
    m, f = screwdyn.generate_rotors(5, 6, a, family="rack-asymmetric", points_per_lobe=400)
    assert screwdyn.conjugacy_check(m, f, a, 120)["contact_fraction"] == 1.0


@pytest.mark.parametrize(("kw", "name", "word"), [
    ({"tip_radius": 0.002}, "tip_radius", "at least"),
    ({"male_addendum": 0.03, "tip_radius": 0.029}, "male_addendum", "at most"),
])
def test_rack_refuses_undercut_naming_parameter_and_limit(kw, name, word) -> None:
    # Oracle: the limit in the message is real -- just past it (other parameters as given)
    # the pair generates and passes the overlay; just short of it the generator refuses.
    a = 0.0765
    with pytest.raises(ValueError, match="undercut") as ex:
        screwdyn.generate_rotors(3, 4, a, family="rack", **kw)
    msg = str(ex.value)
    assert f"{name} = " in msg and word in msg
    lim = float(msg.split(f"{name} = ")[1].split(word)[1].split(" m")[0])
    past = dict(kw, **{name: lim * (1.002 if word == "at least" else 0.998)})
    male, female = screwdyn.generate_rotors(3, 4, a, family="rack", points_per_lobe=600,
                                            **past)
    # at the edge of the undercut the envelope is nearly singular: larger chord sag
    assert np.abs(_overlay(male, female, a, n_rot=21)[0]).max() < 5e-5 * a
    short = dict(kw, **{name: lim * (0.99 if word == "at least" else 1.01)})
    with pytest.raises(ValueError, match=name):
        screwdyn.generate_rotors(3, 4, a, family="rack", **short)


@pytest.mark.parametrize(("kw", "match"), [
    ({"tip_radius": 0.02, "root_radius": 0.02}, "overlap"),
    ({"female_addendum": -1e-3}, "female_addendum must be non-negative"),
    ({"male_addendum": 0.05}, "male_addendum = 0.05 m must be below the female pitch radius"),
    ({"female_addendum": 0.04}, "female_addendum = 0.04 m must be below the male pitch"),
    ({"tip_radius": float("nan")}, "tip_radius must be finite"),
    ({"root_radius": -1e-3}, "root_radius must be positive"),
    ({"tip_radius": "big"}, "tip_radius must be a number"),
])
def test_rack_refuses_bad_parameters(kw, match) -> None:
    # Oracle: validation names the parameter, the value and the limit.
    with pytest.raises((ValueError, TypeError), match=match):
        screwdyn.generate_rotors(3, 4, 0.0765, family="rack", **kw)


def test_rack_parameters_only_for_rack_families() -> None:
    # Oracle: validation -- a rack parameter with another family is an error, not ignored.
    with pytest.raises(ValueError, match="tip_radius applies to the rack families only"):
        screwdyn.generate_rotors(5, 6, 0.05, tip_radius=0.01)


# --- ports from a volume ratio ------------------------------------------------------------

def _rack_comp(n: int = 400, nm: int = 5, nf: int = 6, **kw) -> screwdyn.Compressor:
    a = 0.0765
    male, female = screwdyn.generate_rotors(nm, nf, a, family="rack", points_per_lobe=n)
    args = dict(male=male, female=female, center_distance=a, length=0.12,
                wrap_angle=np.radians(300), p_suction=100e3, p_discharge=800e3)
    args.update(kw)
    if "suction_close" not in kw:
        args.setdefault("volume_ratio", 2.6)
    return screwdyn.Compressor(**args)


def test_ports_from_volume_ratio() -> None:
    # Oracle: the definition -- suction_close is the first node of volume_curve() at its
    # maximum, V(discharge_open) = Vmax / vi (the engine's own builtin_volume_ratio and a
    # direct volume_at evaluation), and nothing before discharge_open after the maximum is
    # already below Vmax / vi.
    c = _rack_comp()
    psi, v = c.volume_curve()
    vmax = v.max()
    k = int(np.nonzero(np.isclose(psi, c.suction_close, rtol=0, atol=1e-12))[0][0])
    assert v[k] >= vmax * (1 - 1e-9)
    assert np.all(v[:k] < vmax * (1 - 1e-9))
    assert_allclose(c.volume_at(c.discharge_open), vmax / 2.6, rtol=1e-9)
    assert_allclose(c.builtin_volume_ratio, 2.6, rtol=1e-9)
    mid = (psi > c.suction_close) & (psi < c.discharge_open - 1e-9)
    assert np.all(v[mid] > vmax / 2.6)


def test_replace_recomputes_ports() -> None:
    # Oracle: the definition again after replace() -- a new ratio, a new geometry (longer
    # rotor, other wrap) and explicit ports (which then replace the ratio).
    c = _rack_comp()
    c3 = c.replace(volume_ratio=3.5)
    assert_allclose(c3.builtin_volume_ratio, 3.5, rtol=1e-9)
    assert c3.discharge_open > c.discharge_open
    cw = c.replace(wrap_angle=np.radians(250))
    assert_allclose(cw.builtin_volume_ratio, 2.6, rtol=1e-9)
    assert cw.discharge_open != c.discharge_open
    cp = c.replace(suction_close=c.suction_close, discharge_open=c.discharge_open + 0.1)
    assert cp.volume_ratio is None and cp.builtin_volume_ratio > 2.6  # opens later
    back = cp.replace(volume_ratio=2.6)
    assert_allclose(back.discharge_open, c.discharge_open, rtol=1e-12)


@pytest.mark.parametrize(("kw", "err", "match"), [
    ({"volume_ratio": 2.0, "suction_close": 6.0}, ValueError, "not both"),
    ({"volume_ratio": 0.8}, ValueError, "volume_ratio must be finite and above 1"),
    ({"volume_ratio": float("inf")}, ValueError, "volume_ratio must be finite"),
    ({"volume_ratio": "2"}, TypeError, "volume_ratio must be a number"),
])
def test_volume_ratio_validation(kw, err, match) -> None:
    # Oracle: validation names the argument and the value.
    with pytest.raises(err, match=match):
        _rack_comp(n=200, **kw)


def test_ports_needed_or_ratio() -> None:
    # Oracle: validation -- neither ports nor ratio is an error naming both ways.
    male, female = screwdyn.generate_rotors(5, 6, 0.0765, family="rack", points_per_lobe=200)
    with pytest.raises(TypeError, match="suction_close .* or, instead of both port angles, "
                       "volume_ratio"):
        screwdyn.Compressor(male=male, female=female, center_distance=0.0765, length=0.12,
                            wrap_angle=4.0, p_suction=1e5, p_discharge=8e5)


# --- loads on the rack family ---------------------------------------------------------------

def _work_ratio(c: screwdyn.Compressor, n_angles: int = 181) -> float:
    ld = c.compression_loads(n_angles=n_angles)
    ratio = c.male.lobes / c.female.lobes
    mz = ld.male[:, 5] - ratio * ld.female[:, 5]
    w = -c.male.lobes * float(np.sum(0.5 * (mz[1:] + mz[:-1]) * np.diff(ld.angle)))
    return w / c.indicated_work


@pytest.mark.parametrize("lobes", [(3, 4), (4, 6), (5, 6), (6, 7)])
def test_energy_balance_rack_family_to_0p1_percent(lobes) -> None:
    # Oracle: energy conservation -- over one male revolution the gas-torque work of both
    # rotors (female turning at -N_m/N_f) equals the chambers' p-V work; on the sealing
    # family no partition moves through gas, so it closes to 0.1 % (measured 0.01-0.07 %)
    # and settles as the resolution grows (the change from 1000 to 2000 points/lobe is below
    # 0.05 %).  Both section rules: on this smooth family the polygon rule's work is within
    # 5e-5 of the paper rule's at 1000 points/lobe.
    nm, nf = lobes
    r = [_work_ratio(_rack_comp(n, nm, nf)) for n in (1000, 2000)]
    assert abs(r[0] - 1) < 1e-3 and abs(r[1] - 1) < 1e-3, r
    assert abs(r[1] - r[0]) < 5e-4, r
    poly = _work_ratio(_rack_comp(1000, nm, nf, section_rule="polygon"))
    assert abs(poly - r[0]) < 5e-5, (poly, r)


def test_loads_converge_first_order_on_both_rotors() -> None:
    # Oracle: convergence order -- all six components on both rotors at fixed angles, at 250,
    # 500, 1000, 2000 points/lobe: successive changes shrink by about 2 (first order, from the
    # O(h) seal angles of eq 14 at the tip-flank junctions); the observed order of every
    # component with a change above round-off is between 0.6 and 2.5.  Regression values
    # are not used: only ratios of the code's own changes.
    res = [_rack_comp(n).compression_loads(n_angles=7) for n in (250, 500, 1000, 2000)]
    for side in ("male", "female"):
        tab = np.array([getattr(ld, side) for ld in res])  # (4, 7, 6)
        scale = np.abs(tab[-1]).max(axis=0)
        d1 = np.abs(tab[1] - tab[0]).max(axis=0) / scale
        d3 = np.abs(tab[3] - tab[2]).max(axis=0) / scale
        assert np.all(d3 < 1e-3), (side, d3)
        big = d1 > 1e-6
        order = np.log2(d1[big] / np.maximum(d3[big], 1e-300)) / 2
        assert np.all((order > 0.6) & (order < 2.5)), (side, order)


def test_load_means_converge_with_angle_count() -> None:
    # Oracle: convergence order in the angle count -- the period mean (trapezoid) of every
    # component on both rotors with 31, 61, 121 angles: the change halves with each doubling
    # (first order: the loads jump where the discharge port opens and the chamber pressure
    # jumps to p_discharge; no other jumps on the sealing family).
    c = _rack_comp(500)
    means = []
    for n in (31, 61, 121):
        ld = c.compression_loads(n_angles=n)
        means.append(np.r_[[np.trapezoid(getattr(ld, s), ld.angle, axis=0)
                            for s in ("male", "female")]].ravel())
    means = np.array(means)
    scale = np.abs(means[-1]).max() + 1e-300
    d1 = np.abs(means[1] - means[0]).max() / scale
    d2 = np.abs(means[2] - means[1]).max() / scale
    assert d1 / 2.8 < d2 < d1 / 1.6 and d2 < 5e-3, (d1, d2)


def test_partition_rule_matters_on_circular_family_not_on_rack() -> None:
    # Oracle: the rule for points that never touch (unsealed="interpolate", the default, or
    # the paper's "end-planes") only acts where the seal has a gap: on the rack family every
    # point touches, so both rules give identical loads; on the circular family the female
    # axial force moves by more than 5 % of its peak between the rules (docs/loads.md).
    c = _rack_comp(400, volume_ratio=None, suction_close=6.4, discharge_open=9.5)
    a, b = (c.replace(unsealed=u).compression_loads(n_angles=13) for u in
            ("interpolate", "end-planes"))
    assert_allclose(a.male, b.male, rtol=0, atol=0)
    assert_allclose(a.female, b.female, rtol=0, atol=0)
    male, female = screwdyn.generate_rotors(5, 6, 0.0765, points_per_lobe=400)
    cc = c.replace(male=male, female=female)
    a, b = (cc.replace(unsealed=u).compression_loads(n_angles=13) for u in
            ("interpolate", "end-planes"))
    assert np.abs(a.female[:, 2] - b.female[:, 2]).max() > 0.05 * np.abs(a.female[:, 2]).max()


def test_touch_tolerance_matters_on_circular_family_not_on_rack() -> None:
    # Oracle: the second rule of the blow-hole region -- which points count as touching (the
    # meshing-condition contact within `tolerance` of the other profile; default 2e-4 of the
    # mean outer radius).  From 1e-4 to 4e-4 the circular family's untouched set changes and
    # its mean male F_z moves by more than 0.2 %; on the rack family every point touches at
    # round-off distance, the set and the loads stay identical.
    a = 0.0765
    for fam, moves in (("symmetric-circular", True), ("rack", False)):
        male, female = screwdyn.generate_rotors(5, 6, a, family=fam, points_per_lobe=400)
        rm = 0.5 * (male.max_radius + female.max_radius)
        means, untouched = [], []
        for tol in (1e-4, 4e-4):
            seal = screwdyn.seal_line(male, female, a, tol * rm)
            untouched.append(int(np.isnan(seal.male_angle).sum()))
            c = _rack_comp(400, volume_ratio=None, suction_close=6.4, discharge_open=9.5)
            c = c.replace(male=male, female=female, seal=seal)
            means.append(c.compression_loads(n_angles=13).male.mean(axis=0))
        if moves:
            assert untouched[0] > untouched[1] > 0
            assert abs(means[1][2] - means[0][2]) > 2e-3 * abs(means[0][2])
        else:
            assert untouched == [0, 0]
            assert_allclose(means[1], means[0], rtol=0, atol=0)


# --- independent slice oracle -----------------------------------------------------------------

def _oracle_errors(c: screwdyn.Compressor, nz: int, angles=(1, 4),
                   torque: str = "chord", both: bool = False):
    """Largest |oracle - engine| / peak per component (12: male, then female) at two angles
    of a 7-angle table; both=True: (chord, eq12) from the same seal angles."""
    ld = c.compression_loads(n_angles=7)
    sig = (slice_oracle.seal_angles(c, 0), slice_oracle.seal_angles(c, 1))
    peak = np.r_[np.abs(ld.male).max(axis=0), np.abs(ld.female).max(axis=0)]
    out = []
    for tq in (("chord", "eq12") if both else (torque,)):
        err = np.zeros(12)
        for i in angles:
            om, of = slice_oracle.slice_loads(c, ld.angle[i], nz, sig, torque=tq)
            err = np.maximum(err, np.abs(np.r_[om, of] - np.r_[ld.male[i], ld.female[i]]) / peak)
        out.append(err)
    return tuple(out) if both else out[0]


def test_slice_oracle_agrees_with_engine_rack_5_6() -> None:
    # Oracle: tests/slice_oracle.py -- z slices, arcs of constant pressure, chord forces and
    # p(|b|^2-|a|^2)/2 torques; its own seal angles (meshing condition on the Cartesian
    # polygon), chamber labels and z integration (label changes located in z).  Shares with
    # the engine: the profile tables, the geometry and the pressure curve p(psi).  All six
    # components on both rotors within 0.2 % of each component's peak (measured 0.06 %: both
    # sides' O(h) seal angles).
    # The two torque rules of the oracle (the polygon's, the paper's w R R') differ on this
    # family only by discretisation, O(h^2): below 0.1 % of each peak here (measured
    # 0.05 % at 200 and 0.0034 % at 800 points/lobe).
    c = _rack_comp(300)
    err = _oracle_errors(c, nz=300)
    assert np.all(err < 2e-3), err
    ld = c.compression_loads(n_angles=7)
    peak = np.r_[np.abs(ld.male).max(axis=0), np.abs(ld.female).max(axis=0)]
    modes = [np.r_[slice_oracle.slice_loads(c, ld.angle[2], 300, torque=t)] for t in
             ("chord", "eq12")]
    assert np.all(np.abs(modes[0] - modes[1]) < 1e-3 * peak)


def _circ_comp(n: int, nm: int = 5, nf: int = 6) -> screwdyn.Compressor:
    male, female = screwdyn.generate_rotors(nm, nf, 0.0765, points_per_lobe=n)
    return _rack_comp(200, nm, nf).replace(male=male, female=female)


def test_slice_oracle_agrees_with_engine_circular_5_6() -> None:
    # Oracle: the slice oracle on the circular family (about 18 % of the male points never
    # touch; the documented rules for them, implemented on its own: touching = within 2e-4 of
    # the mean outer radius at the meshing-condition contact, untouched points take the seal
    # angle interpolated along the groove).  With torque="eq12" the torque-like terms (M_z,
    # F_z and the kappa parts of M_x, M_y) use the paper's quadrature w R R' (eqs 12, 14, 16,
    # the oracle's own code): it then shares that formula with the engine, and checks the
    # chamber bookkeeping; F_x, F_y and the rest stay the polygon's.  All twelve components
    # within 0.3 % of their peaks at 400 points/lobe (measured 0.10 %).
    err = _oracle_errors(_circ_comp(400), nz=300, torque="eq12")
    assert np.all(err < 3e-3), err


@pytest.mark.parametrize("lobes", [(3, 4), (4, 6), (5, 6)])
def test_slice_oracle_labels_match_engine_circular(lobes) -> None:
    # Oracle: the slice oracle's own seal angles and chamber labels (meshing condition on the
    # polygon, its touch test, interpolation along the groove, groove birth) against the
    # engine's (SealLine, Compressor.side), compared here and nowhere used by the oracle.
    # The same points are untouched, and the label of every line -- seal angle minus groove
    # birth, the birth modulo the chamber period -- agrees to the seal angles' O(h) (a few
    # mrad at 400 points/lobe); the chamber's end psi_end to 1e-3 rad.
    nm, nf = lobes
    c = _circ_comp(400, nm, nf)
    for s, raw in ((0, c._seal.male_angle), (1, c._seal.female_angle)):
        eng = c._model.side(s)
        sig = slice_oracle.seal_angles(c, s)
        lab = slice_oracle._labels(c, s, sig)
        assert_allclose(np.isnan(sig), np.isnan(np.asarray(raw)), rtol=0, atol=0)
        assert_allclose(lab["sigma"] - lab["birth"], eng["sigma"] - eng["sigma_min"],
                        rtol=0, atol=5e-3)
        period = eng["period"]
        db = np.mod(lab["birth"] - eng["sigma_min"] + 0.5 * period, period) - 0.5 * period
        assert np.abs(db).max() < 5e-3
        assert abs(lab["psi_end"] - eng["psi_end"]) < 1e-3


def test_torque_quadrature_at_the_circular_female_wall() -> None:
    # Oracle: the polygon of the tabulated section.  The circular female's groove overhangs
    # (its circle is not star-shaped about the female centre), so the single-valued polar
    # table has a radial wall between the land and the groove: R drops by more than 10 % of
    # R_fo between two neighbouring points, at every resolution.  There the paper's quadrature
    # gives the land's corner line the torque share w R R' (eqs 12, 14, 16), where the
    # polygon gives the point the exact (|m|^2 - |r|^2)/2 up to the segment's midpoint m: the
    # largest difference of any point is at the wall, of the order of (a - b)^2 / 8, and it
    # does not shrink with resolution.  Where a chamber boundary dwells on the wall (the
    # wall's foot is untouched; the seal angle jumps from the land's corner to the groove) the
    # two put the pressure change at different radii, and the female F_z and M_z differ by
    # per cent of their peak: on 3/4 at 400 points/lobe above 2 % with the polygon's torques
    # and below 1 % with eq12 (measured 4.4 % and 0.55 %), the other components within 0.3 %.
    for n in (400, 1600):
        _, female = screwdyn.generate_rotors(3, 4, 0.0765, points_per_lobe=n)
        th, r = np.asarray(female.theta), np.asarray(female.radius)
        step = np.abs(np.diff(r))
        walls = np.nonzero(step > 0.1 * female.max_radius)[0]  # one each side of the groove
        assert walls.size == 2
        w = slice_oracle._eq12_torque_weights(th, r, female.lobes)
        x, y = r * np.cos(th), r * np.sin(th)
        pitch = 2 * np.pi / female.lobes
        xn = np.r_[x, r[0] * np.cos(th[0] + pitch)]
        yn = np.r_[y, r[0] * np.sin(th[0] + pitch)]
        xm, ym = 0.5 * (xn[:-1] + xn[1:]), 0.5 * (yn[:-1] + yn[1:])  # segment i -> i+1
        m2 = xm ** 2 + ym ** 2
        cell = 0.5 * (m2 - np.roll(m2, 1))  # exact polygon torque share of each point
        d = np.abs(w - cell)
        assert int(d.argmax()) in np.r_[walls, walls + 1]
        assert d.max() > 0.5 * step[walls].min() ** 2 / 8
    err_chord, err_eq12 = _oracle_errors(_circ_comp(400, 3, 4), nz=300, both=True)
    assert err_chord[[8, 11]].min() > 2e-2 and err_eq12[[8, 11]].max() < 1e-2
    others = np.r_[0:8, 9, 10]
    assert np.all(err_chord[others] < 3e-3), err_chord


@pytest.mark.slow
@pytest.mark.parametrize(("family", "lobes"), [
    ("rack", (3, 4)), ("rack", (4, 6)), ("rack", (6, 7)),
    ("symmetric-circular", (3, 4)), ("symmetric-circular", (4, 5)),
    ("symmetric-circular", (4, 6)), ("symmetric-circular", (5, 6)),
    ("symmetric-circular", (6, 7)), ("paper", (6, 7)),
])
def test_slice_oracle_converges_to_engine(family, lobes) -> None:
    # Oracle: as above for more lobe combinations and both families, at 200 and 800
    # points/lobe (nz = 0.75 points/lobe; the z integration is converged there): the largest
    # difference over the twelve components shrinks by more than 2 and ends below 0.2 % of
    # the component's peak.  Rack: the polygon's torques (nothing shared but the tables,
    # geometry and p(psi)); circular: the paper's torque quadrature (see the 5/6 test).
    # Circular at 800 points/lobe also with the polygon's torques: every component but the
    # female F_z and M_z within 0.3 %, those two off by 0.3 % to 5 % of their peak (the wall).
    nm, nf = lobes
    if family == "rack":
        e = [_oracle_errors(_rack_comp(n, nm, nf), nz=3 * n // 4).max() for n in (200, 800)]
    else:  # circular; "paper": the paper's working case (circular 6/7, A = 36 mm, its ports)
        def make(n: int) -> screwdyn.Compressor:
            if family == "paper":
                return screwdyn.cases.paper1997_compressor(points_per_lobe=n)
            return _circ_comp(n, nm, nf)

        e = [_oracle_errors(make(200), nz=150, torque="eq12").max()]
        chord, eq12 = _oracle_errors(make(800), nz=600, both=True)
        e.append(eq12.max())
        assert np.all(np.delete(chord, [8, 11]) < 3e-3), chord
        assert 3e-3 < chord[[8, 11]].max() < 5e-2, chord
    assert e[1] < e[0] / 2 and e[1] < 2e-3, e


# --- case files -------------------------------------------------------------------------------

def test_case_file_new_machine_uses_rack_family_and_volume_ratio() -> None:
    # Oracle: the API route -- a generated pair in a case file is the rack family unless the
    # file names another, and ports.volume_ratio gives the same ports as
    # Compressor(volume_ratio=...) built by hand (shares the public API only).
    from screwdyn.config import casefile

    data = {"geometry": {"source": "generated", "male_lobes": 5, "female_lobes": 6,
                         "center_distance": 0.0765, "length": 0.12,
                         "wrap_angle": float(np.radians(300)),
                         "generator": {"points_per_lobe": 300}},
            "ports": {"volume_ratio": 2.6},
            "pressures": {"suction": 100e3, "discharge": 800e3}}
    comp = casefile.build_compressor(casefile.parse_case(data))
    ref = _rack_comp(300)
    assert_allclose(comp.male.radius, ref.male.radius, rtol=0, atol=0)
    assert_allclose([comp.suction_close, comp.discharge_open],
                    [ref.suction_close, ref.discharge_open], rtol=1e-12)
    data["geometry"]["generator"]["family"] = "symmetric-circular"
    circ = casefile.build_compressor(casefile.parse_case(data))
    assert circ.male.min_radius == pytest.approx(0.0765 * 5 / 11, rel=1e-12)
    data["ports"]["suction_close"] = 6.0
    with pytest.raises(casefile.CaseError, match="ports.volume_ratio.*not both"):
        casefile.parse_case(data)


# --- the polygon section rule (Compressor(section_rule="polygon"), docs/loads.md) ----------

def test_polygon_rule_agrees_with_the_slice_oracle_chords() -> None:
    # Oracle: tests/slice_oracle.py with torque="chord" -- every term from the tabulated
    # polygon, with its own seal angles, chamber labels and z integration.  Shares with the
    # engine: the tables, the geometry, p(psi) and the polygon as the section (not the code:
    # numpy arcs split at the seal points against the engine's whole per-point cells).  On the
    # circular 3/4 pair, whose female wall the paper's rule misses (the test above: female F_z,
    # M_z more than 2 % off), the polygon rule brings F_z and M_z within 0.8 % of their peaks
    # (measured 0.52 %: a chamber boundary dwells on the wall, where whole cells and split
    # arcs differ by O(h)) and every other component within 0.3 % (measured 0.17 %); on the
    # rack 5/6 pair all twelve within 0.2 % (measured 0.15 %).
    err = _oracle_errors(_circ_comp(400, 3, 4).replace(section_rule="polygon"), nz=300)
    assert np.all(err[[8, 11]] < 8e-3) and np.all(np.delete(err, [8, 11]) < 3e-3), err
    err = _oracle_errors(_rack_comp(300, section_rule="polygon"), nz=300)
    assert np.all(err < 2e-3), err


def test_polygon_and_paper_rules_agree_at_second_order_on_a_smooth_section() -> None:
    # Oracle: convergence order -- on the rack family (no near-radial part) the two section
    # rules are two quadratures of the same integrals: their largest difference over the six
    # components of both rotors (relative to each component's peak) falls by about 4 per
    # doubling of the resolution (measured 4.0e-4, 1.0e-4, 2.6e-5 at 250, 500, 1000 points/lobe).
    d = []
    for n in (250, 500, 1000):
        c = _rack_comp(n)
        a = c.compression_loads(n_angles=7)
        b = c.replace(section_rule="polygon").compression_loads(n_angles=7)
        assert a.section_rule == "paper" and b.section_rule == "polygon"
        d.append(max(float((np.abs(getattr(a, s) - getattr(b, s)).max(axis=0)
                            / np.abs(getattr(b, s)).max(axis=0)).max())
                     for s in ("male", "female")))
    assert d[0] < 1e-3 and 3.0 < d[0] / d[1] < 5.5 and 3.0 < d[1] / d[2] < 5.5, d


def test_polygon_rule_z_trapezoid_converges_to_exact() -> None:
    # Oracle: convergence order -- with z_intervals = m the polygon rule integrates along each
    # helix by the composite trapezoid (eqs 16-17); against the exact helix integrals its
    # error falls by 4 per doubling of m (second order).
    c = _rack_comp(300, section_rule="polygon")
    ex = c.compression_loads(n_angles=7)
    err = []
    for m in (16, 32):
        t = c.compression_loads(n_angles=7, z_intervals=m)
        err.append(max(float(np.abs(getattr(t, s) - getattr(ex, s)).max()
                             / np.abs(getattr(ex, s)).max()) for s in ("male", "female")))
    assert 3.5 < err[0] / err[1] < 4.5 and err[1] < 5e-3, err


def test_section_rule_is_validated() -> None:
    # Oracle: validation names the argument and the value (Python and engine).
    c = _rack_comp(200)
    with pytest.raises(ValueError, match="section_rule must be 'paper' or 'polygon', got 'x'"):
        c.replace(section_rule="x")
    with pytest.raises(ValueError, match="section_rule must be 'paper' or 'polygon'"):
        c._model.loads(3, "central", 0, "exact")


def test_polygon_rule_leaves_the_circular_female_drift() -> None:
    # Oracle: convergence in resolution, both rules on the paper's circular pair -- the mean
    # female F_z over a period (61 angles) moves by more than 5 % from 1000 to 2000
    # points/lobe with either rule (measured 11.9 % paper, 11.7 % polygon), while the male
    # F_z moves by less than 0.5 %: the drift is the partition of the untouched region, not
    # the section quadrature (docs/loads.md, "Section rule").
    for rule in ("paper", "polygon"):
        fz = []
        for n in (1000, 2000):
            c = screwdyn.cases.paper1997_compressor(points_per_lobe=n).replace(section_rule=rule)
            ld = c.compression_loads(n_angles=61)
            fz.append((ld.male[:, 2].mean(), ld.female[:, 2].mean()))
        (m1, f1), (m2, f2) = fz
        assert abs(f2 - f1) > 0.05 * abs(f2), (rule, fz)
        assert abs(m2 - m1) < 5e-3 * abs(m2), (rule, fz)


@pytest.mark.parametrize("lobes", [(3, 4), (5, 6), (6, 8)])
def test_contact_path_is_the_rack_construction(lobes: tuple[int, int]) -> None:
    # Oracle: the rack's own contact construction (docs/geometry.md, "Meshing condition"):
    # rack point (x, y) with unit tangent (t_x, t_y) touches at (x - s, y) about the pitch
    # point, s = x + y t_y / t_x, i.e. at (r_m + y, y t_y / t_x) in the project's axes.
    # Shares the rack points (the tables are exact envelope points of them) and their seal
    # angles, not SealLine.curve's placement of a table point at its seal angle.  The
    # tangents here are numpy central differences, exact on the straight flank and at the
    # arcs' interior to round-off; at the few points next to an arc/flank junction or a pitch
    # end they mix two segments (hence the 1e-3 A bound of the largest distance).
    nm, nf = lobes
    a = 0.0765
    rp = screwdyn.rack_pair(nm, nf, a, points_per_lobe=2000)
    x, y = np.asarray(rp["rack_x"]), np.asarray(rp["rack_y"])
    tx, ty = np.gradient(x), np.gradient(y)
    ref = np.c_[a * nm / (nm + nf) + y, y * ty / tx]
    for rotor in ("male", "female"):
        pts = screwdyn.contact_path(rp["seal"], rotor)
        d = np.min(np.hypot(pts[:, None, 0] - ref[None, :, 0], pts[:, None, 1] - ref[None, :, 1]),
                   axis=1)
        assert np.quantile(d, 0.99) < 1e-12 * a, rotor
        assert d.max() < 1e-3 * a, rotor


@pytest.mark.parametrize("family", ["rack", "symmetric-circular"])
def test_contact_path_passes_the_pitch_point_inside_the_housing(family: str) -> None:
    # Oracle: Camus' theorem (every contact point's common normal passes the pitch point, so
    # the path of a conjugate pair passes it: within the table spacing), and the contact
    # points lie inside both bores (the outer circles, from the tables' largest radii).
    a = 0.0765
    for nm, nf in ((3, 4), (4, 6), (5, 6), (6, 7)):
        male, female = screwdyn.generate_rotors(nm, nf, a, family=family, points_per_lobe=800)
        seal = screwdyn.seal_line(male, female, a)
        r1, r2 = float(np.max(male.radius)), float(np.max(female.radius))
        for rotor in ("male", "female"):
            pts = screwdyn.contact_path(seal, rotor)
            assert pts.shape[1] == 2 and pts.shape[0] > 100
            rm = a * nm / (nm + nf)
            assert np.min(np.hypot(pts[:, 0] - rm, pts[:, 1])) < 5e-3 * a
            assert np.all(np.hypot(pts[:, 0], pts[:, 1]) <= r1 * (1 + 1e-12))
            assert np.all(np.hypot(pts[:, 0] - a, pts[:, 1]) <= r2 * (1 + 1e-12))


@pytest.mark.parametrize("lobes", [(3, 4), (5, 6), (6, 8)])
def test_cusp_contact_distance_against_the_rack_construction(lobes: tuple[int, int]) -> None:
    # Oracle: the cusps as the closed-form intersection of the outer circles (numpy) and the
    # contact path of the rack construction (r_m + y, y t_y / t_x) of
    # test_contact_path_is_the_rack_construction; shares the rack and the tables.  Tolerance
    # 3e-4 A (measured 0.9-1.4e-4 A): that oracle's tangent estimate next to the tip-arc/flank
    # junction, which is the path's point nearest the cusp.  Both cusps alike (a symmetric
    # rack).
    nm, nf = lobes
    a = 0.0765
    rp = screwdyn.rack_pair(nm, nf, a, points_per_lobe=2000)
    comp = screwdyn.Compressor(male=rp["male"], female=rp["female"], center_distance=a,
                               length=0.12, wrap_angle=np.radians(300), volume_ratio=2.6,
                               p_suction=1e5, p_discharge=8e5, seal=rp["seal"])
    r1, r2 = float(np.max(comp.male.radius)), float(np.max(comp.female.radius))
    xc = (a ** 2 + r1 ** 2 - r2 ** 2) / (2 * a)
    yc = np.sqrt(r1 ** 2 - xc ** 2)
    x, y = np.asarray(rp["rack_x"]), np.asarray(rp["rack_y"])
    tx, ty = np.gradient(x), np.gradient(y)
    px, py = a * nm / (nm + nf) + y, y * ty / tx
    ref = (np.min(np.hypot(px - xc, py + yc)), np.min(np.hypot(px - xc, py - yc)))
    got = comp.cusp_contact_distance
    assert_allclose(got, ref, rtol=0, atol=3e-4 * a)
    assert got[0] == pytest.approx(got[1], rel=1e-9)
    assert 0.1 * yc < got[0] < yc  # short of the cusp, but on its side of the pitch point


def test_cusp_contact_distance_regression_values() -> None:
    # Regression values (the program's own output; the table of docs/geometry.md, "Contact
    # path and the section plot"): how far each family's contact path stops short of the
    # housing cusps, A = 76.5 mm, 1000 points/lobe, to 0.01 mm.
    table = {(3, 4): (18.51, 11.55), (4, 6): (16.97, 11.16), (5, 6): (16.17, 11.20),
             (6, 7): (15.31, 11.02)}
    a = 0.0765
    for (nm, nf), expected in table.items():
        for family, want in zip(("rack", "symmetric-circular"), expected):
            m, f = screwdyn.generate_rotors(nm, nf, a, family=family, points_per_lobe=1000)
            comp = screwdyn.Compressor(male=m, female=f, center_distance=a, length=0.12,
                                       wrap_angle=np.radians(300), volume_ratio=2.6,
                                       p_suction=1e5, p_discharge=8e5)
            hp, lp = comp.cusp_contact_distance
            assert hp * 1e3 == pytest.approx(want, abs=0.005), (nm, nf, family)
            assert lp * 1e3 == pytest.approx(want, abs=0.005), (nm, nf, family)
