"""A new 5/6 air compressor on rack-generated sealing rotors, ports from a volume ratio.

Run: ``python3 examples/air_5_6.py`` (``--plot``: also the rotor pair with its housing and
contact path, ``air_5_6_rotors.png``).  Prints the rack, the port angles chosen from the
built-in volume ratio, the compression loads on both rotors and the energy balance; then the
same compressor with the chamber model (leakage, ideal-gas air) and its male rotor on damped
supports under gravity, compression loads and unbalance: damped modes, peak bearing loads and
bearing lives.  The case file ``examples/air_5_6.toml`` describes the same machine.
"""

from __future__ import annotations

import sys

import numpy as np

import screwdyn

A = 0.0765  # m, centre distance
pair = screwdyn.rack_pair(5, 6, A, points_per_lobe=1000)
male, female = pair["male"], pair["female"]
q = pair["parameters"]
print(f"rack pitch {pair['pitch'] * 1e3:.2f} mm, male addendum {q['male_addendum'] * 1e3:.2f} mm,"
      f" flank normal {np.degrees(pair['leading_flank_angle']):.1f} deg from the pitch line")
print(f"male tip diameter {2e3 * male.max_radius:.1f} mm, female {2e3 * female.max_radius:.1f} mm")
check = screwdyn.conjugacy_check(male, female, A, n_rot=180)
print(f"contact on {100 * check['contact_fraction']:.0f} % of the points, largest interference "
      f"{check['max_interference'] * 1e6:.3f} um")

comp = screwdyn.Compressor(male=male, female=female, center_distance=A, length=0.12,
                           wrap_angle=np.radians(300), volume_ratio=2.6,
                           p_suction=100e3, p_discharge=800e3, seal=pair["seal"])
print(f"suction closes at {np.degrees(comp.suction_close):.1f} deg, discharge opens at "
      f"{np.degrees(comp.discharge_open):.1f} deg (built-in vi {comp.builtin_volume_ratio:.3f})")
print(f"displacement {comp.displacement * 1e6:.0f} cm^3/rev, indicated work "
      f"{comp.indicated_work:.1f} J/rev")
if "--plot" in sys.argv:  # both rotors, the housing cusps and where the rotors touch
    comp.plot_section(0.0, path="air_5_6_rotors.png")

ld = comp.compression_loads(n_angles=181)
for name, tab in (("male", ld.male), ("female", ld.female)):
    lo, hi = tab.min(axis=0), tab.max(axis=0)
    print(f"{name:6s} Fx {lo[0]:8.1f}..{hi[0]:8.1f} N  Fy {lo[1]:8.1f}..{hi[1]:8.1f} N  "
          f"Fz {lo[2]:7.1f}..{hi[2]:7.1f} N  Mz {lo[5]:6.2f}..{hi[5]:6.2f} N m")
ratio = comp.male.lobes / comp.female.lobes
mz = ld.male[:, 5] - ratio * ld.female[:, 5]
work = -comp.male.lobes * float(np.sum(0.5 * (mz[1:] + mz[:-1]) * np.diff(ld.angle)))
print(f"gas-torque work / p-V work = {work / comp.indicated_work:.4f}")

# The chamber model instead of the polytropic curve: ideal-gas air through 30 um clearances at
# 3000 rpm (docs/thermodynamics.md); its pressure then drives the loads.
speed = 2 * np.pi * 50  # rad/s, male
gas = screwdyn.ChamberModel(gas=screwdyn.IdealGas.air(), suction_temperature=293.15, speed=speed,
                            clearances=screwdyn.Clearances(interlobe=30e-6, housing=30e-6,
                                                           end_face=30e-6))
hot = comp.replace(chamber_model=gas)
cyc = hot.cycle()
print(f"chamber model: volumetric efficiency {cyc.volumetric_efficiency:.3f}, isentropic "
      f"{cyc.isentropic_efficiency:.3f}, indicated power {cyc.indicated_power / 1e3:.2f} kW")

# The male rotor on damped supports (2 kN s/m at the roller stations), under gravity, its
# compression loads and a small unbalance, from the static equilibrium (docs/machine.md); then
# its damped modes and the ISO 281 lives of its bearings (docs/life.md).
rb, bb = screwdyn.bearings.nu205(), screwdyn.bearings.qj205()
system = screwdyn.RotorSystem(
    screwdyn.Rotor(mass=6.0, inertia=0.047, polar_inertia=0.0048), speed=speed,
    supports=[screwdyn.Support(rb, 0.11, damping=2e3), screwdyn.Support(rb, -0.11, damping=2e3),
              screwdyn.Support(bb, -0.125)],
    load_position=0.06, gravity=(0.0, -9.81, 0.0))
ldh = hot.compression_loads(n_angles=121)
load = (screwdyn.PeriodicLoad(ldh.angle, ldh.male, speed=speed)
        + screwdyn.UnbalanceLoad(mass_eccentricity=1e-5, position=0.0))
freq, zeta = system.damped_modes(load)
print("damped modes (Hz, damping ratio):",
      ", ".join(f"{f:.0f} ({z:.3f})" for f, z in zip(freq, zeta)))
run = system.simulate(load, t_end=0.02, dt=5e-6, initial="equilibrium")
peak = np.abs(run.bearing_loads[:, 0, :2]).max(axis=0)
print(f"suction roller peak |fx|, |fy| = {peak[0]:.0f}, {peak[1]:.0f} N")
for life in run.life_table(settling_time=0.005):
    print(f"  {life}")
