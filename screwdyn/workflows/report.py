"""``screwdyn paper``: the seed paper's complete working case, its figures and a summary.

Sections (each writes its figures; a section that fails is reported with its error in the
summary instead of failing the whole report):

* Fig. 4  -- compression loads on the male and female rotors against male angle;
* Fig. 5  -- suction bearing forces of the male rotor with ideal simple supports;
* Fig. 10 -- impulse response x, z, phi of the centre of gravity (Table 3 impulse);
* Fig. 11 -- x-y locus of the centre of gravity;
* Fig. 12 -- spectra of x, z, phi with f_b, f_z, f_i and the side bands;
* Fig. 13 -- dominant frequencies against the numbers of rollers and balls;
* Fig. 14 -- dominant frequencies against rotor mass and moment of inertia;
* Fig. 15 -- coupled against ideal suction bearing forces under compression loads (male,
  and the female rotor on the same bearings and rotor data, an assumption: the paper gives
  no female data), with :func:`screwdyn.workflows.studies.coupled_vs_ideal`;
* Fig. 16 -- spectra of the suction bearing force x, ideal and coupled;
* extra: p-V diagram and Campbell diagram.

``summary.md`` has our numbers next to the paper's; ``summary.json`` the same as data.
"""

from __future__ import annotations

import json
import math
import os
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import plotting
from ..config.casefile import CaseConfig, build_system, parse_case, simulate_kwargs

__all__ = ["PAPER_VALUES", "PaperReport", "run_paper"]

#: Numbers the paper reports (section 4 text).
PAPER_VALUES = {
    "f_b": (2280.0, "Hz", "dominant frequency of x (roller bearings), Fig. 12a"),
    "f_z": (420.0, "Hz", "dominant frequency of z (ball bearing), Fig. 12b"),
    "f_i": (float("nan"), "Hz", "higher dominant frequency of phi (rocking), Fig. 12c; "
            "value not stated"),
    "ratio": (2.0, "-", "peak coupled / ideal suction bearing force x, Fig. 15 vs Fig. 5"),
}


@dataclass
class PaperReport:
    """What ``run_paper`` produced: numbers, figures, skipped sections."""

    out_dir: Path
    numbers: dict[str, float] = field(default_factory=dict)
    figures: dict[str, str] = field(default_factory=dict)
    skipped: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    studies: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    lives: dict[str, list[dict[str, Any]]] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"numbers": self.numbers, "figures": self.figures, "skipped": self.skipped,
                "notes": self.notes, "studies": self.studies, "lives": self.lives}


def _phi_peaks(t: np.ndarray, phi: np.ndarray, f_b: float, f_i: float | None = None,
               n: int = 6, significance: float = 0.02) -> dict[str, Any]:
    """f_i, and f_b and the side bands f_1 = f_i - f_b, f_2 = f_i + f_b if the phi spectrum
    shows them.

    A peak counts only if it is a local maximum within 10 % of f_b of its expected place and
    at least ``significance`` times the f_i peak; otherwise it is reported as absent (NaN).
    """
    import screwdyn

    peaks = np.asarray(screwdyn.dominant_frequencies(t, phi, n=n, min_separation=100.0))
    out: dict[str, Any] = {"phi_peaks": peaks.tolist()}
    if f_i is None:
        cand = [p for p in peaks if not (math.isfinite(f_b) and abs(p - f_b) < 0.1 * f_b)]
        if not cand:
            return out
        f_i = float(cand[0])
    if not math.isfinite(f_i):
        return out
    out["f_i"] = f_i
    if len(peaks) > 1:
        out["phi_sideband_spacing"] = float(abs(peaks[1] - peaks[0]))
    if not math.isfinite(f_b):
        return out
    spec_f, spec_a = screwdyn.spectrum(t, phi, pad=4)
    a_i = float(np.max(spec_a[np.abs(spec_f - f_i) < 0.02 * f_i]))
    for name, target in (("f_b_in_phi", f_b), ("f_1", f_i - f_b), ("f_2", f_i + f_b)):
        win = np.flatnonzero(np.abs(spec_f - target) < 0.1 * f_b)
        win = win[(win > 0) & (win < spec_a.size - 1)]
        local = win[(spec_a[win] > spec_a[win - 1]) & (spec_a[win] >= spec_a[win + 1])]
        if local.size:
            k = local[np.argmax(spec_a[local])]
            if spec_a[k] >= significance * a_i:
                out[name] = float(spec_f[k])
                continue
        out[name] = float("nan")
    return out


def _frequencies(run: Any) -> dict[str, Any]:
    """f_b, f_z, f_i as :func:`screwdyn.workflows.studies.impulse_frequencies` reads them, plus the
    significance-checked f_b and side bands of the phi spectrum (:func:`_phi_peaks`)."""
    from .studies import impulse_frequencies

    base = impulse_frequencies(run)
    # f_i as in studies: the strongest phi peak above 5 kHz
    out: dict[str, Any] = _phi_peaks(run.time, run.displacement[:, 4], base.f_b, base.f_i)
    out.update(base.as_dict())
    return out


def loads_table_markdown(points_per_lobe: int = 2000, n_angles: int = 181) -> str:
    """The README's table of the paper compressor's compression loads (min..max over a lobe
    period of each rotor, next to Table 3), generated here so a test can check it for drift.
    """
    import screwdyn

    from ..config.presets import PAPER1997

    ld = screwdyn.cases.paper1997_compressor(points_per_lobe).compression_loads(n_angles)
    male, female = np.asarray(ld.male), np.asarray(ld.female)
    paper = [*PAPER1997.impulse_force, None]
    rows = [f"| quantity ({points_per_lobe} points/lobe, {n_angles} angles) | male min..max | "
            "female min..max | paper (Table 3, one instant, male) |", "|---|---|---|---|"]
    for k, (name, unit) in enumerate((("Fx", "N"), ("Fy", "N"), ("Fz", "N"), ("Mx", "N m"),
                                      ("My", "N m"), ("Mz", "N m"))):
        cells = [f"{t[:, k].min():.3g} .. {t[:, k].max():.3g}" for t in (male, female)]
        ref = "-" if paper[k] is None else f"{paper[k]:.3g}"
        rows.append(f"| {name} ({unit}) | {cells[0]} | {cells[1]} | {ref} |")
    return "\n".join(rows) + "\n"


def _study_metrics(run: Any) -> dict[str, float]:
    """f_b, f_z, f_i (Hz) of one study case (:func:`_frequencies`), for the sweep loop."""
    nums = _frequencies(run)
    return {k: float(nums.get(k, float("nan"))) for k in ("f_b", "f_z", "f_i")}


def _geometry_reactions(ld: Any, system: Any) -> np.ndarray:
    """(n, 2): the compressor's own simple-support statics of the male rotor
    (``CompressionLoads.bearing_reactions``, suction bearing force [x, y] on the rotor) for
    the first two supports of ``system``, whose positions it takes in the suction-plane frame
    (``z - load_position``)."""
    z_s, z_d = (float(sup[1]) - system.load_position for sup in system.supports[:2])
    return np.asarray(ld.bearing_reactions(z_suction=z_s, z_discharge=z_d).male_suction,
                      dtype=float)


class _Section:
    """Run one report section; one that fails is recorded (``skipped``) with its error and
    the report goes on."""

    def __init__(self, report: PaperReport, log: Callable[[str], None]) -> None:
        self.report = report
        self.log = log

    def __call__(self, name: str, fn: Callable[[], None]) -> None:
        t0 = time.monotonic()
        try:
            fn()
        except Exception as exc:  # noqa: BLE001 - one broken section must not lose the rest
            tb = traceback.extract_tb(exc.__traceback__)[-1]
            msg = f"{type(exc).__name__}: {exc} (at {Path(tb.filename).name}:{tb.lineno})"
            self.report.skipped[name] = f"failed: {msg}"
            self.log(f"  {name}: FAILED ({msg})")
            return
        self.log(f"  {name}: done in {time.monotonic() - t0:.1f} s")


def run_paper(out_dir: str | os.PathLike[str] = "paper-results", *, quick: bool = False,
              log: Callable[[str], None] | None = None,
              progress: Callable[[float], None] | None = None,
              study_points: int | None = None) -> PaperReport:
    """Run the paper's working case and write figures 4, 5, 10-16 and ``summary.md``.

    Parameters
    ----------
    out_dir : path-like
        Output directory (created).
    quick : bool
        Shorter runs and coarser steps (for tests and a first look); numbers are less precise.
    log : callable, optional
        Receives one line per section.
    progress : callable, optional
        Fraction of sections done.
    study_points : int, optional
        Points per parameter study (default 7, quick 3).
    """
    import screwdyn

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rep = PaperReport(out_dir=out)
    say = log or (lambda s: None)
    section = _Section(rep, say)
    base: CaseConfig = parse_case({"case": {"name": "paper1997"}})
    if quick:
        base = base.with_values({"integrator.t_end": 0.01, "integrator.dt": 2e-6})
    npts = study_points or (3 if quick else 7)
    # one male revolution at the case's speed
    t_end_comp = 0.01 if quick else 2.0 * math.pi / base.operation.speed_rad_s
    state: dict[str, Any] = {}
    fig = rep.figures

    def impulse_run(cfg: CaseConfig) -> Any:
        system = build_system(cfg)
        return system.simulate(screwdyn.cases.paper1997_impulse(), **simulate_kwargs(cfg))

    def s_impulse() -> None:
        run = impulse_run(base)
        state["impulse"] = run
        run.save(out / "impulse.h5", case=base)
        plotting.plot_response(run, path=out / "fig10_response.png",
                               title="Fig. 10: impulse response of the centre of gravity")
        fig["10"] = "fig10_response.png"
        plotting.plot_orbit(run, 0.0, path=out / "fig11_orbit.png",
                            title="Fig. 11: locus of the centre of gravity")
        fig["11"] = "fig11_orbit.png"
        nums = _frequencies(run)
        rep.numbers.update({k: v for k, v in nums.items() if k != "phi_peaks"})
        if not math.isfinite(nums.get("f_1", math.nan)):
            rep.notes.append("phi spectrum: no side band at f_i - f_b or f_i + f_b above 2 % "
                             "of the f_i peak; the strongest side bands are "
                             f"{nums.get('phi_sideband_spacing', math.nan):.0f} Hz from f_i")
        rep.notes.append("phi spectral peaks (Hz, strongest first): "
                         + ", ".join(f"{p:.0f}" for p in nums.get("phi_peaks", [])))
        marks = {k: nums[k] for k in ("f_b", "f_z", "f_i", "f_1", "f_2")
                 if math.isfinite(nums.get(k, math.nan))}
        plotting.plot_spectrum(run, fmax=max(16000.0, 1.3 * marks.get("f_2", 0.0)),
                               marks=marks, path=out / "fig12_spectra.png",
                               title="Fig. 12: spectra of x, z and phi")
        fig["12"] = "fig12_spectra.png"
        system = build_system(base)
        static = screwdyn.ConstantLoad(screwdyn.cases.PAPER1997_IMPULSE)
        nat = system.natural_frequencies(static)
        rep.notes.append("natural frequencies linearised about the equilibrium under the "
                         "Table 3 load held static (Hz): " + ", ".join(f"{f:.0f}" for f in nat)
                         + " (a cross-check: the free response after the pulse is nonlinear)")

    def study(path: str, values: Sequence[float], label: str, key: str, fname: str,
              title: str, which: Sequence[str]) -> None:
        """One parameter study (Figs 13-14) through the sweep loop (``run_sweep``: the one
        parameter-study loop; cases kept in OUT/studies/<key> and reused by a rerun)."""
        from .sweep import run_sweep

        res = run_sweep(base, {path: list(values)}, out / "studies" / key,
                        metrics=_study_metrics)
        if res.failed:
            raise RuntimeError(f"{len(res.failed)} case(s) of the {key} study failed, e.g. "
                               f"{res.failed[0].params}: {res.failed[0].error}")
        rows = {"value": [float(v) for v in res.column(path)],
                **{k: [float(v) for v in res.column(k)] for k in ("f_b", "f_z", "f_i")}}
        rep.studies[key] = rows
        plotting.plot_parameter_study(rows["value"], {k: rows[k] for k in which},
                                      xlabel=label, path=out / fname, title=title)

    def s_fig13() -> None:
        rollers = np.unique(np.round(np.linspace(8, 16, npts))).astype(int).tolist()
        # 15 balls of the QJ205's diameter are the most that fit on its pitch circle
        balls = np.unique(np.round(np.linspace(9, 15, npts))).astype(int).tolist()
        study("bearings.suction.n_rollers+bearings.discharge.n_rollers", rollers,
              "number of rollers (both NU205)", "n_rollers", "fig13a_rollers.png",
              "Fig. 13a: effect of the number of rollers", ("f_b", "f_i", "f_z"))
        study("bearings.thrust.n_balls", balls, "number of balls (QJ205)", "n_balls",
              "fig13b_balls.png", "Fig. 13b: effect of the number of balls",
              ("f_b", "f_i", "f_z"))
        fig["13"] = "fig13a_rollers.png, fig13b_balls.png"

    def s_fig14() -> None:
        masses = np.linspace(1.0, 4.0, npts).tolist()
        inertias = np.linspace(2e-4, 8e-4, npts).tolist()
        study("rotor.mass", masses, "rotor mass (kg)", "mass", "fig14a_mass.png",
              "Fig. 14a: effect of the rotor mass", ("f_b", "f_i", "f_z"))
        study("rotor.inertia", inertias, "moment of inertia about x, y (kg m^2)", "inertia",
              "fig14b_inertia.png", "Fig. 14b: effect of the moment of inertia",
              ("f_b", "f_i"))
        fig["14"] = "fig14a_mass.png, fig14b_inertia.png"

    def compressor() -> Any:
        if "comp" not in state:
            state["comp"] = screwdyn.cases.paper1997_compressor()
        return state["comp"]

    def loads() -> Any:
        if "loads" not in state:
            state["loads"] = compressor().compression_loads(n_angles=181)
        return state["loads"]

    def s_fig4() -> None:
        ld = loads()
        plotting.plot_loads_vs_angle(ld.angle, ld.male, ld.female,
                                     path=out / "fig4_compression_loads.png",
                                     title="Fig. 4: compression loads")
        fig["4"] = "fig4_compression_loads.png"
        male = np.asarray(ld.male)
        rep.numbers["peak_male_Fx"] = float(np.max(np.abs(male[:, 0])))
        rep.numbers["peak_male_Fy"] = float(np.max(np.abs(male[:, 1])))
        rep.numbers["mean_male_Mz"] = float(np.mean(male[:, 5]))
        rep.numbers["mean_female_Mz"] = float(np.mean(np.asarray(ld.female)[:, 5]))
        comp = compressor()
        if hasattr(comp, "seal_line") and hasattr(comp, "male"):  # (a real Compressor)
            plotting.plot_rotor_section(comp, path=out / "fig1_rotors.png",
                                        title="Fig. 1: screwdyn's 6/7 pair, A = 36 mm")
            fig["1"] = "fig1_rotors.png"
        vc, pc = getattr(comp, "volume_curve", None), getattr(comp, "pressure_curve", None)
        if vc is not None and pc is not None:
            (_, vol), (_, pres) = vc(), pc()
            if np.shape(vol) == np.shape(pres):
                plotting.plot_pv(vol, pres, path=out / "pv_diagram.png")
                fig["p-V"] = "pv_diagram.png"

    def ideal(rotor: str) -> np.ndarray:
        """(n_angles, 2): ideal simple-support suction force [x, y] on the rotor."""
        from .studies import ideal_support_loads

        table = np.asarray(getattr(loads(), rotor), dtype=float)[:, :5]
        return ideal_support_loads(build_system(base), table)[:, 0, :2]

    def s_fig5() -> None:
        ld = loads()
        r = ideal("male")
        from ..plotting import _figure, _finish

        f, axes = _figure(1, height=3.2)
        a = np.degrees(np.asarray(ld.angle))
        axes[0, 0].plot(a, r[:, 0], "-+", ms=3, label="R_sx")
        axes[0, 0].plot(a, r[:, 1], "-o", ms=3, label="R_sy")
        # the compressor's own simple-support statics, as a cross-check of ours
        geo = _geometry_reactions(ld, build_system(base))
        axes[0, 0].plot(a, geo[:, 0], "k--", lw=0.8, label="R_sx (Compressor)")
        rep.numbers["compressor_ideal_peak_suction_x_male"] = float(np.max(np.abs(geo[:, 0])))
        axes[0, 0].set_xlabel("male rotor angle (deg)")
        axes[0, 0].set_ylabel("force on rotor (N)")
        axes[0, 0].legend()
        axes[0, 0].grid(alpha=0.3)
        f.suptitle("Fig. 5: suction bearing forces, ideal simple supports (male)")
        _finish(f, out / "fig5_ideal_suction.png")
        fig["5"] = "fig5_ideal_suction.png"
        rep.numbers["ideal_peak_suction_x_male"] = float(np.max(np.abs(r[:, 0])))

    def s_fig15(rotor: str) -> Callable[[], None]:
        def go() -> None:
            from .studies import coupled_vs_ideal

            ld = loads()
            cfg = base.with_values({"integrator.t_end": t_end_comp})
            system = build_system(cfg)
            load = screwdyn.PeriodicLoad(ld.angle, getattr(ld, rotor), system.speed)
            kw = simulate_kwargs(cfg)
            t_end, dt = kw.pop("t_end"), kw.pop("dt")
            cmp_ = coupled_vs_ideal(system, load, t_end=t_end, dt=dt, **kw)
            run = cmp_.run
            run.save(out / f"compression_{rotor}.h5", case=cfg.with_values(
                {"excitation.type": "compression", "excitation.rotor": rotor}))
            ideal_t = cmp_.ideal[:, 0, :2]
            plotting.plot_bearing_loads(run, 0, ("fx", "fy"), ideal=(run.time, ideal_t),
                                        path=out / f"fig15_suction_forces_{rotor}.png",
                                        title=f"Fig. 15: suction bearing forces ({rotor}), "
                                        "coupled vs ideal")
            rep.numbers[f"coupled_peak_suction_x_{rotor}"] = float(
                np.max(np.abs(cmp_.coupled[:, 0, 0])))
            rep.numbers[f"ideal_peak_suction_x_{rotor}"] = float(
                np.max(np.abs(cmp_.ideal[:, 0, 0])))
            rep.lives[rotor] = _paper_lives(run)
            rep.numbers[f"ratio_{rotor}"] = float(cmp_.peak_ratio[0, 0])
            rep.numbers[f"ratio_y_{rotor}"] = float(cmp_.peak_ratio[0, 1])
            # Fig. 16: spectra of the suction force x, ideal against coupled
            fq, a_ideal, a_coupled = cmp_.spectra(support=0, component=0)
            keep = fq <= 15000
            f16, axes = plotting._figure(2, height=2.4)
            for ax, (lbl, amp) in zip(axes[:, 0], (("ideal", a_ideal), ("coupled", a_coupled))):
                ax.plot(fq[keep], amp[keep], lw=0.7)
                ax.set_ylabel(f"{lbl} R_sx (N)")
                ax.grid(alpha=0.3)
            axes[-1, 0].set_xlabel("frequency (Hz)")
            f16.suptitle(f"Fig. 16: spectrum of the suction bearing force x ({rotor})")
            plotting._finish(f16, out / f"fig16_spectrum_{rotor}.png")
            fig[f"15 ({rotor})"] = f"fig15_suction_forces_{rotor}.png"
            fig[f"16 ({rotor})"] = f"fig16_spectrum_{rotor}.png"
        return go

    def s_campbell() -> None:
        system = build_system(base)
        speeds = np.linspace(0.0, 2.0, 9) * system.speed
        load = screwdyn.ConstantLoad(screwdyn.cases.PAPER1997_IMPULSE)
        freqs = system.campbell(speeds, load)
        plotting.plot_campbell(speeds, freqs, path=out / "campbell.png",
                               title="Campbell diagram, linearised about the Table 3 load "
                               "held static")
        fig["Campbell"] = "campbell.png"

    sections: list[tuple[str, Callable[[], None]]] = [
        ("impulse response (Figs 10-12)", s_impulse),
        ("parameter study rollers/balls (Fig. 13)", s_fig13),
        ("parameter study mass/inertia (Fig. 14)", s_fig14),
        ("Campbell diagram", s_campbell),
        ("compression loads (Fig. 4)", s_fig4),
        ("ideal suction bearing forces (Fig. 5)", s_fig5),
        ("coupled vs ideal, male (Figs 15-16)", s_fig15("male")),
        ("coupled vs ideal, female (Figs 15-16)", s_fig15("female")),
    ]
    for i, (name, fn) in enumerate(sections):
        section(name, fn)
        if progress is not None:
            progress((i + 1) / len(sections))
    if "ratio_female" in rep.numbers:
        rep.notes.append("female rotor: the paper gives no mass or bearing data for it; the "
                         "male rotor's (Table 2) and bearings are used.")
    _write_summary(rep, quick)
    return rep


def _paper_lives(run: Any) -> list[dict[str, Any]]:
    """The life table of a compression-load run (results/life.py summary_lives) with the
    catalogue rating's L10h beside ISO 281's formula where the catalogue preset has one."""
    from ..model.bearings import CATALOGUE_RATINGS, nu205, qj205
    from ..results.life import _support_bearing, bearing_life, summary_lives

    presets = {"NU205": nu205(), "QJ205": qj205()}
    rows = summary_lives(run)
    for r in rows:
        if r.get("error"):
            continue
        b, _, _ = _support_bearing(run, r["support"])
        # the catalogue size of the paper's bearing: same type and Table 1 geometry
        key = next((k for k, p in presets.items() if type(p) is type(b)
                    and np.allclose(p.__getstate__()[:4], b.__getstate__()[:4],  # type: ignore[index]
                                    rtol=1e-9,
                                    atol=0.0)), None)
        cat = CATALOGUE_RATINGS.get(key) if key else None
        if cat is not None:
            life = bearing_life(run, r["support"], float(cat["C"]), r["settling_time"])
            r["catalogue"], r["catalogue_C"], r["catalogue_L10h"] = (
                f"{cat['manufacturer']} {cat['designation']}", float(cat["C"]), life.L10h)
            r["catalogue_source"] = str(cat["source"])
        elif key:
            r["catalogue_missing"] = key
    return rows


def _fmt(v: Any, digits: int = 4) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def _write_summary(rep: PaperReport, quick: bool) -> None:
    from ..results.files import atomic_path

    n = rep.numbers
    lines = ["# screwdyn: the seed paper's working case", ""]
    if quick:
        lines += ["*Quick mode: short runs, coarse steps; numbers are indicative only.*", ""]
    lines += ["| quantity | paper | screwdyn | note |", "|---|---|---|---|"]
    rows = [
        ("f_b, dominant frequency of x (Hz)", "~2280", n.get("f_b"), "roller bearings"),
        ("f_z, dominant frequency of z (Hz)", "~420", n.get("f_z"), "ball bearing"),
        ("f_b seen in phi (Hz)", "= f_b", n.get("f_b_in_phi"),
         "lower phi peak; '-' = not above 2 % of the f_i peak"),
        ("f_i, higher phi frequency (Hz)", "not stated", n.get("f_i"), "rocking mode"),
        ("phi side-band spacing (Hz)", "f_b", n.get("phi_sideband_spacing"),
         "distance of the strongest side band from f_i"),
        ("f_1 side band (Hz)", "f_i - f_b", n.get("f_1"),
         f"f_i - f_b = {_fmt((n.get('f_i') or math.nan) - (n.get('f_b') or math.nan))}"),
        ("f_2 side band (Hz)", "f_i + f_b", n.get("f_2"),
         f"f_i + f_b = {_fmt((n.get('f_i') or math.nan) + (n.get('f_b') or math.nan))}"),
        ("peak coupled / ideal suction force x, male", "~2", n.get("ratio_male"),
         "Fig. 15 vs Fig. 5"),
        ("peak coupled / ideal suction force y, male", "-", n.get("ratio_y_male"), ""),
        ("peak coupled / ideal suction force x, female", "-", n.get("ratio_female"),
         "female on the male's rotor data"),
        ("ideal peak suction force x, male (N)", "Fig. 5", n.get("ideal_peak_suction_x_male"),
         ""),
        ("coupled peak suction force x, male (N)", "Fig. 15",
         n.get("coupled_peak_suction_x_male"), ""),
        ("ideal peak suction force x by Compressor.bearing_reactions (N)", "Fig. 5",
         n.get("compressor_ideal_peak_suction_x_male"), "cross-check of the statics"),
    ]
    for q, paper, ours, note in rows:
        lines.append(f"| {q} | {paper} | {_fmt(ours)} | {note} |")
    from ..results.files import write_csv

    write_csv(rep.out_dir / "summary.csv",
              [{"quantity": q, "paper": paper,
                "screwdyn": float(ours) if ours is not None else float("nan"), "note": note}
               for q, paper, ours, note in rows])
    lines += ["", "## Parameter studies (Figs 13-14)", "",
              "Change of each frequency over the studied range, (last - first) / first, "
              "beside what the paper says:", "",
              "| study | range | f_b | f_z | f_i | paper |", "|---|---|---|---|---|---|"]
    claims = {"n_rollers": "f_b, f_i rise with the rollers; f_z unchanged",
              "n_balls": "f_z varies with the balls; f_b, f_i unchanged",
              "mass": "f_b, f_z fall with the mass; f_i no significant change",
              "inertia": "f_b little changed; f_i varies with I"}
    for key, st in rep.studies.items():
        def rel(k: str, st: dict[str, list[float]] = st) -> str:
            a, b = st[k][0], st[k][-1]
            return f"{(b - a) / a:+.1%}" if a and math.isfinite(a) and math.isfinite(b) \
                else "-"
        lines.append(f"| {key} | {_fmt(st['value'][0])} .. {_fmt(st['value'][-1])} | "
                     f"{rel('f_b')} | {rel('f_z')} | {rel('f_i')} | {claims.get(key, '')} |")
    lines.append("")
    for key, rows_ in rep.studies.items():
        lines.append(f"**{key}**: value -> f_b / f_z / f_i (Hz)")
        lines.append("")
        for v, fb, fz, fi in zip(rows_["value"], rows_["f_b"], rows_["f_z"], rows_["f_i"]):
            lines.append(f"- {_fmt(v)}: {_fmt(fb)} / {_fmt(fz)} / {_fmt(fi)}")
        lines.append("")
    if rep.lives:
        lines += ["## Bearing life under the compression loads (ISO 281, docs/life.md)", "",
                  "| rotor | support | type | C formula (kN) | P (N) | L10h (h) | catalogue | "
                  "L10h catalogue C (h) | element-based L10h (h) |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for rotor, rows_l in rep.lives.items():
            for r in rows_l:
                if r.get("error"):
                    lines.append(f"| {rotor} | {r['name']} | {r['error']} ||||||| ")
                    continue
                cat = (f"{r['catalogue']}, C = {r['catalogue_C'] / 1e3:g} kN"
                       if "catalogue" in r else "- (none found to cite)")
                lines.append(f"| {rotor} | {r['name']} | {r['bearing_type']} | "
                             f"{_fmt(r['C'] / 1e3)} | {_fmt(r['P'])} | {_fmt(r['L10h'])} | "
                             f"{cat} | {_fmt(r.get('catalogue_L10h'))} | "
                             f"{_fmt(r['element_L10h'])} |")
        all_rows = [r for rows_l in rep.lives.values() for r in rows_l]
        cited = {r["catalogue"]: (r["catalogue_source"], r["C"] / r["catalogue_C"])
                 for r in all_rows if "catalogue" in r}
        missing = sorted({r["catalogue_missing"] for r in all_rows if "catalogue_missing" in r})
        lines += ["", f"First {_fmt(all_rows[0]['settling_time'])} s of each run left out as "
                  "transient.  C formula: ISO 281's formula on the paper's Table 1 geometry, "
                  "which is not the catalogue design (docs/life.md)."]
        for name, (src, ratio) in cited.items():
            lines.append(f"Catalogue {name}: {src}; C formula / C catalogue = {ratio:.3f}.")
        for key in missing:
            lines.append(f"{key}: no catalogue rating was found to cite; its life uses ISO 281's "
                         "formula only.")
        lines.append("")
    lines += ["## Figures", ""]
    for k, names in rep.figures.items():
        lines.append(f"- Fig. {k}: {names}")
    if rep.skipped:
        lines += ["", "## Not produced", ""]
        for k, why in rep.skipped.items():
            lines.append(f"- {k}: {why}")
    if rep.notes:
        lines += ["", "## Notes", ""] + [f"- {s}" for s in rep.notes]
    with atomic_path(rep.out_dir / "summary.md") as tmp:
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with atomic_path(rep.out_dir / "summary.json") as tmp:
        tmp.write_text(json.dumps(rep.to_dict(), indent=1, default=float), encoding="utf-8")
