// screwdyn._core: the private extension module.  Only calls the bind_* functions.
#include "pybind11.hpp"

#include "screwdyn/errors.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "screwdyn engine (private): use the public screwdyn package instead.";
#ifdef SCREWDYN_VERSION
  m.attr("__version__") = SCREWDYN_VERSION;
#endif
  bind_bearings(m);
  bind_rotor_system(m);
  bind_geometry(m);
  bind_life(m);
  bind_chamber(m);
  // The engine's SolverError becomes screwdyn.SolverError with its reason, time and state
  // (a RuntimeError subclass; plain RuntimeError with the message if the package is absent).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const screwdyn::SolverError& e) {
      try {
        py::object cls = py::module_::import("screwdyn.errors").attr("SolverError");
        py::object exc = cls(e.reason(), e.time(), e.state());
        PyErr_SetObject(cls.ptr(), exc.ptr());
      } catch (py::error_already_set&) {
        PyErr_SetString(PyExc_RuntimeError, e.what());
      }
    }
  });
}
