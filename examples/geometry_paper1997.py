"""The paper's working case end to end: rotors, seal line, cycle, loads, reactions.

Run with ``PYTHONPATH=. python3 examples/geometry_paper1997.py`` (add ``--plot`` for figures
like the paper's Figures 4 and 5; matplotlib is imported only then).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import screwdyn

comp = screwdyn.cases.paper1997_compressor()
print(f"built-in volume ratio {comp.builtin_volume_ratio:.3f}, "
      f"displacement {comp.displacement * 1e6:.1f} cm^3/rev, "
      f"indicated work {comp.indicated_work:.1f} J/rev, "
      f"p before discharge {comp.pressure_before_discharge / 1e3:.0f} kPa")

ld = comp.compression_loads(n_angles=181)
names = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
for rotor, table in (("male", ld.male), ("female", ld.female)):
    for k, name in enumerate(names):
        print(f"{rotor:6s} {name}: {table[:, k].min():9.2f} .. {table[:, k].max():9.2f}")
r = ld.bearing_reactions()
print("male suction bearing Rx, Ry (N):", r.male_suction.min(axis=0), r.male_suction.max(axis=0))

# The same rotors read back from the sample files with their tabulated seal data.
data = Path(__file__).parent / "data"
seal = screwdyn.load_seal_line(data / "paper1997_male.txt", data / "paper1997_female.txt",
                               screwdyn.cases.PAPER1997_CENTER_DISTANCE)
tab = comp.replace(male=seal.male, female=seal.female, seal=seal)
print(f"from files (400 points/lobe): V_i = {tab.builtin_volume_ratio:.3f}, "
      f"mean male Fx = {tab.compression_loads(61).male[:, 0].mean():.1f} N")

if "--plot" in sys.argv:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 4, figsize=(16, 4))  # paper Figures 4(a)-(c) and 5
    deg = np.degrees(ld.angle)
    for k in range(3):
        ax[0].plot(deg, ld.male[:, k], label=names[k])
    ax[1].plot(deg, ld.male[:, 3], label="Mx")
    ax[1].plot(deg, ld.male[:, 4], label="My")
    ax[2].plot(deg, ld.male[:, 5], label="Mz male")
    ax[2].plot(deg, ld.female[:, 5], label="Mz female")
    ax[3].plot(deg, r.male_suction[:, 0], label="Rsx")
    ax[3].plot(deg, r.male_suction[:, 1], label="Rsy")
    for a in ax:
        a.set_xlabel("male angle (deg)")
        a.legend()
    plt.show()
