"""Benchmark of the geometry and compression-load engine (issues 4 and 5, "Speed").

Run with ``PYTHONPATH=. python3 benchmarks/bench_geometry.py``.  Reports the best of a few
repetitions (the machine may be shared): generating the 6/7 pair with 2000 points per lobe and
its seal line, building the chamber cycle at 0.5 deg, and the full load table (181 angles,
both rotors, 2000 points per lobe).
"""

from __future__ import annotations

import time
from typing import Callable

import numpy as np

import screwdyn


def best_of(fn: Callable[[], object], repeat: int = 5) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    n = 2000
    a = screwdyn.cases.PAPER1997_CENTER_DISTANCE
    t_pair, (male, female) = best_of(lambda: screwdyn.generate_rotors(6, 7, a, points_per_lobe=n))
    t_seal, seal = best_of(lambda: screwdyn.seal_line(male, female, a))

    def build() -> screwdyn.Compressor:
        return screwdyn.Compressor(
            male=male, female=female, center_distance=a, length=96e-3, wrap_angle=3.7385,
            suction_close=float(np.radians(427)), discharge_open=float(np.radians(488)),
            p_suction=310e3, p_discharge=1048e3, polytropic_index=1.4, seal=seal,
            angle_step=float(np.radians(0.5)))

    t_cycle, comp = best_of(build)
    t_loads, ld = best_of(lambda: comp.compression_loads(n_angles=181))
    psi, _ = comp.volume_curve()
    total = t_pair + t_seal + t_cycle
    print(f"points per lobe                  {n} (male and female; {13 * n} on both rotors)")
    print(f"generate 6/7 pair                {1e3 * t_pair:8.1f} ms")
    print(f"seal line (meshing condition)    {1e3 * t_seal:8.1f} ms")
    print(f"volume/pressure cycle ({psi.size} pts)  {1e3 * t_cycle:8.1f} ms")
    print(f"  pair + seal + cycle            {1e3 * total:8.1f} ms   (target: well under 1 s)")
    print(f"load table 181 angles, 2 rotors  {1e3 * t_loads:8.1f} ms   (target: well under 100 ms)")
    fx = ld.male[:, 0]
    print(f"male Fx range                    {fx.min():.1f} .. {fx.max():.1f} N")


if __name__ == "__main__":
    main()
