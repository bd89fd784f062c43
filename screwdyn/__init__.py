"""screwdyn: rotor-bearing dynamics and compression loads of twin-screw compressors.

The engine is C++ (Eigen, SUNDIALS CVODE); this package is its Python face.  All inputs and
outputs are SI: m, kg, s, N, N m, Pa, rad, rad/s.  See ``docs/`` for the theory and the map
from every equation of the paper to the code.
"""

from __future__ import annotations

from . import _core, bearings, cases  # noqa: E402
from .analysis import dominant_frequencies, find_peaks, spectrum
from .bearings import BallBearing, Bearing, RollerBearing
from .compressor import *  # noqa: F403
from .compressor import __all__ as _compressor_all
from .errors import SolverError
from .geometry import *  # noqa: F403
from .geometry import __all__ as _geometry_all
from .rotor import (
    ConstantLoad,
    LinearSupport,
    Load,
    PeriodicLoad,
    PulseLoad,
    Rotor,
    RotorSystem,
    Run,
    SumLoad,
)

__version__ = _core.__version__

__all__ = [
    "BallBearing",
    "Bearing",
    "ConstantLoad",
    "LinearSupport",
    "Load",
    "PeriodicLoad",
    "PulseLoad",
    "RollerBearing",
    "Rotor",
    "RotorSystem",
    "Run",
    "SolverError",
    "SumLoad",
    "dominant_frequencies",
    "find_peaks",
    "spectrum",
    "bearings",
    "cases",
    *_geometry_all,
    *_compressor_all,
]
