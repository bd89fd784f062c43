// Rotor geometry, chambers and compression loads (filled in by the geometry work).
#include "pybind11.hpp"

void bind_geometry(py::module_& m) { (void)m; }
