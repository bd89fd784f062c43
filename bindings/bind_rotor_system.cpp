// Bindings of the rotor, the loads and the rotor system.
#include "pybind11.hpp"

void bind_rotor_system(py::module_& m) { (void)m; }
