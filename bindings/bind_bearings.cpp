// Bindings of the rolling-element bearings and the Hertz contact helpers.
#include "pybind11.hpp"

#include "screwdyn/bearing.hpp"
#include "screwdyn/errors.hpp"
#include "screwdyn/hertz.hpp"

using namespace screwdyn;

namespace {

Vec5 as_vec5(const Eigen::Ref<const Eigen::VectorXd>& v, const char* name) {
  if (v.size() != 5)
    throw InvalidArgument(std::string(name) + " must have shape (5,), got (" +
                          std::to_string(v.size()) + ",)");
  return Vec5(v);
}

}  // namespace

void bind_bearings(py::module_& m) {
  auto h = m.def_submodule("hertz", "Hertz contact constants (Harris).");
  h.def("elliptic_k", &hertz::elliptic_k, py::arg("m"),
        "Complete elliptic integral of the first kind K(m), parameter m = k^2.");
  h.def("elliptic_e", &hertz::elliptic_e, py::arg("m"),
        "Complete elliptic integral of the second kind E(m), parameter m = k^2.");
  h.def("curvature_function_of_kappa", &hertz::curvature_function_of_kappa, py::arg("kappa"));
  h.def(
      "contact_parameters",
      [](double fr) {
        auto p = hertz::contact_parameters(fr);
        py::dict d;
        d["kappa"] = p.kappa;
        d["a_star"] = p.a_star;
        d["b_star"] = p.b_star;
        d["delta_star"] = p.delta_star;
        return d;
      },
      py::arg("curvature_difference"),
      "Dimensionless Hertz parameters kappa, a*, b*, delta* for a curvature difference F(rho).");
  h.def(
      "ball_inner_curvature",
      [](double D, double r, double dm, double a) {
        auto c = hertz::ball_inner_curvature(D, r, dm, a);
        return py::make_tuple(c.sum, c.difference);
      },
      py::arg("ball_diameter"), py::arg("groove_radius"), py::arg("pitch_diameter"),
      py::arg("contact_angle"), "(curvature sum 1/m, curvature difference) of the inner contact.");
  h.def(
      "ball_outer_curvature",
      [](double D, double r, double dm, double a) {
        auto c = hertz::ball_outer_curvature(D, r, dm, a);
        return py::make_tuple(c.sum, c.difference);
      },
      py::arg("ball_diameter"), py::arg("groove_radius"), py::arg("pitch_diameter"),
      py::arg("contact_angle"), "(curvature sum 1/m, curvature difference) of the outer contact.");
  h.def(
      "ball_contact_constant",
      [](double sum, double diff) { return hertz::ball_contact_constant({sum, diff}); },
      py::arg("curvature_sum"), py::arg("curvature_difference"),
      "Eq (21) in SI, N/m^1.5.");
  h.def("roller_contact_constant", &hertz::roller_contact_constant, py::arg("effective_length"),
        "Eq (22) in SI, N/m^(10/9).");
  h.def("combined_constant", &hertz::combined_constant, py::arg("k_inner"), py::arg("k_outer"),
        py::arg("n"), "Eq (23).");

  py::class_<Bearing, std::shared_ptr<Bearing>> b(m, "Bearing",
                                                   "Base class of the rolling-element bearings.");
  b.def_property_readonly("n_elements", &Bearing::n_elements)
      .def_property_readonly("pitch_diameter", &Bearing::pitch_diameter)
      .def_property_readonly("radial_clearance", &Bearing::radial_clearance)
      .def_property_readonly("exponent", &Bearing::exponent,
                             "Load-deflection exponent n of eq (20): 10/9 roller, 3/2 ball.")
      .def_property_readonly("deflection_constant", &Bearing::deflection_constant,
                             "Combined K of eq (23), SI: N/m^(10/9) roller, N/m^1.5 ball.")
      .def_property_readonly("carries_axial", &Bearing::carries_axial)
      .def("cage_speed", &Bearing::cage_speed, py::arg("shaft_speed"),
           "Eq (36): cage angular speed (rad/s) for a shaft speed in rad/s, outer race fixed.")
      .def(
          "loads",
          [](const Bearing& self, const Eigen::Ref<const Eigen::VectorXd>& d, double cage) {
            return Eigen::VectorXd(self.loads(as_vec5(d, "disp"), cage));
          },
          py::arg("disp"), py::arg("cage_angle") = 0.0,
          "Loads [fx, fy, fz, mx, my] (N, N m) the bearing applies to the rotor for an inner-race\n"
          "displacement disp = [x, y, z, theta, phi] (m, rad); cage_angle is psi_0 (rad).")
      .def(
          "stiffness",
          [](const Bearing& self, const Eigen::Ref<const Eigen::VectorXd>& d, double cage) {
            return RowMatrix(self.stiffness(as_vec5(d, "disp"), cage));
          },
          py::arg("disp"), py::arg("cage_angle") = 0.0,
          "Analytic 5x5 stiffness -d loads / d disp.")
      .def(
          "element_loads",
          [](const Bearing& self, const Eigen::Ref<const Eigen::VectorXd>& d, double cage) {
            return self.element_loads(as_vec5(d, "disp"), cage);
          },
          py::arg("disp"), py::arg("cage_angle") = 0.0,
          "Normal load Q_j (N) of each rolling element, shape (Z,).")
      .def(
          "static_displacement",
          [](const Bearing& self, const Eigen::Ref<const Eigen::VectorXd>& f, double cage) {
            return Eigen::VectorXd(self.static_displacement(as_vec5(f, "load"), cage));
          },
          py::arg("load"), py::arg("cage_angle") = 0.0,
          "Inner-race displacement that balances an external load on the inner race.")
      .def("__repr__", &Bearing::describe);

  py::class_<RollerBearing, Bearing, std::shared_ptr<RollerBearing>>(
      m, "RollerBearing",
      "Cylindrical roller bearing, line contact n = 10/9 (paper eqs 22, 37-39).\n\n"
      "Parameters (SI): n_rollers; roller_diameter, effective_length, pitch_diameter and\n"
      "radial_clearance in m.")
      .def(py::init<int, double, double, double, double>(), py::arg("n_rollers"),
           py::arg("roller_diameter"), py::arg("effective_length"), py::arg("pitch_diameter"),
           py::arg("radial_clearance") = 0.0)
      .def_property_readonly("n_rollers", &RollerBearing::n_elements)
      .def_property_readonly("roller_diameter", &RollerBearing::element_diameter)
      .def_property_readonly("effective_length", &RollerBearing::effective_length)
      .def(py::pickle(
          [](const RollerBearing& r) {
            return py::make_tuple(r.n_elements(), r.element_diameter(), r.effective_length(),
                                  r.pitch_diameter(), r.radial_clearance());
          },
          [](py::tuple t) {
            return std::make_shared<RollerBearing>(t[0].cast<int>(), t[1].cast<double>(),
                                                   t[2].cast<double>(), t[3].cast<double>(),
                                                   t[4].cast<double>());
          }));

  py::class_<BallBearing, Bearing, std::shared_ptr<BallBearing>>(
      m, "BallBearing",
      "Angular-contact / four-point contact ball bearing, point contact n = 3/2 (eqs 21, 24-34).\n\n"
      "Parameters (SI): n_balls; ball_diameter, pitch_diameter, inner_groove_radius,\n"
      "outer_groove_radius, radial_clearance in m; contact_angle in rad; four_point: two opposed\n"
      "contact sets (carries axial load both ways) or the paper's single set.")
      .def(py::init<int, double, double, double, double, double, double, bool>(),
           py::arg("n_balls"), py::arg("ball_diameter"), py::arg("pitch_diameter"),
           py::arg("inner_groove_radius"), py::arg("outer_groove_radius"),
           py::arg("contact_angle"), py::arg("radial_clearance") = 0.0,
           py::arg("four_point") = true)
      .def_property_readonly("n_balls", &BallBearing::n_elements)
      .def_property_readonly("ball_diameter", &BallBearing::element_diameter)
      .def_property_readonly("inner_groove_radius", &BallBearing::inner_groove_radius)
      .def_property_readonly("outer_groove_radius", &BallBearing::outer_groove_radius)
      .def_property_readonly("contact_angle", &BallBearing::nominal_contact_angle)
      .def_property_readonly("four_point", &BallBearing::four_point)
      .def_property_readonly("n_sets", &BallBearing::n_sets)
      .def_property_readonly("curvature_centre_distance", &BallBearing::curvature_centre_distance,
                             "A = r_i + r_o - D (m), eq (25).")
      .def_property_readonly("inner_centre_radius", &BallBearing::inner_centre_radius,
                             "r_j of eq (28) (m).")
      .def_property_readonly("k_inner", &BallBearing::k_inner, "K_i of eq (21), N/m^1.5.")
      .def_property_readonly("k_outer", &BallBearing::k_outer, "K_o of eq (21), N/m^1.5.")
      .def(
          "contact_angles",
          [](const BallBearing& self, const Eigen::Ref<const Eigen::VectorXd>& d, double cage) {
            auto a = self.contact_angles(as_vec5(d, "disp"), cage);
            if (!self.four_point()) return py::cast(Eigen::VectorXd(a.col(0)));
            return py::cast(RowMatrix(a));
          },
          py::arg("disp"), py::arg("cage_angle") = 0.0,
          "Loaded contact angles alpha_j (rad) of eq (29): shape (Z,), or (Z, 2) for four_point.")
      .def(
          "set_loads",
          [](const BallBearing& self, const Eigen::Ref<const Eigen::VectorXd>& d, double cage) {
            return RowMatrix(self.set_loads(as_vec5(d, "disp"), cage));
          },
          py::arg("disp"), py::arg("cage_angle") = 0.0,
          "Normal load of each element and contact set (N), shape (Z, n_sets).")
      .def(py::pickle(
          [](const BallBearing& r) {
            return py::make_tuple(r.n_elements(), r.element_diameter(), r.pitch_diameter(),
                                  r.inner_groove_radius(), r.outer_groove_radius(),
                                  r.nominal_contact_angle(), r.radial_clearance(),
                                  r.four_point());
          },
          [](py::tuple t) {
            return std::make_shared<BallBearing>(
                t[0].cast<int>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>(),
                t[4].cast<double>(), t[5].cast<double>(), t[6].cast<double>(), t[7].cast<bool>());
          }));
}
