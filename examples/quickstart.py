"""The README's fifteen lines: the paper's rotor, its impulse response and a bearing."""

import numpy as np

import screwdyn
from screwdyn import cases

system = cases.paper1997_system()                 # Tables 1-2: 2 x NU205 + QJ205, 3600 rpm
run = system.simulate(cases.paper1997_impulse(),  # Table 3 as a 2 us pulse
                      t_end=0.05, dt=1e-6, method="average-acceleration")
f, amp = screwdyn.spectrum(run.time, run.displacement[:, 0])
print(screwdyn.dominant_frequencies(run.time, run.displacement[:, 0], n=1))  # ~2200 Hz
print(run.bearing_loads.shape, run.stats["wall_time"])       # (50001, 3, 5), ~0.07 s

rb = screwdyn.RollerBearing(n_rollers=12, roller_diameter=6.5e-3, effective_length=6.5e-3,
                            pitch_diameter=39e-3)
print(rb.loads([5e-6, 0, 0, 0, 0]), rb.stiffness(np.zeros(5)).shape)
print(system.natural_frequencies(cases.PAPER1997_IMPULSE))   # linearised, Hz
