"""screwdyn: rotor-bearing dynamics and compression loads of twin-screw compressors.

The engine is C++ (Eigen, SUNDIALS CVODE); this package is its Python face.  All inputs and
outputs are SI: m, kg, s, N, N m, Pa, rad, rad/s.  See ``docs/`` for the theory and the map
from every equation of the paper to the code.
"""

from __future__ import annotations

from . import _core
from .bearings import BallBearing, Bearing, RollerBearing
from .errors import SolverError
from .geometry import *  # noqa: F403
from .geometry import __all__ as _geometry_all
from .compressor import *  # noqa: F403
from .compressor import __all__ as _compressor_all

from . import bearings, cases  # noqa: E402

__version__ = _core.__version__

__all__ = [
    "BallBearing",
    "Bearing",
    "RollerBearing",
    "SolverError",
    "bearings",
    "cases",
    *_geometry_all,
    *_compressor_all,
]
