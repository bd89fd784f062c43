// Hertzian point- and line-contact constants (Harris, Rolling Bearing Analysis).
//
// Paper eqs (20)-(23): Q = K delta^n, K_{i,o} of a ball contact from the curvature sum and
// the dimensionless deflection delta*, of a roller contact from the effective length, and
// the combined constant of two contacts in series.
#pragma once

namespace screwdyn::hertz {

// Complete elliptic integrals of the first and second kind, K(m) and E(m), with parameter
// m = k^2 in [0, 1), by the arithmetic-geometric mean (accurate to machine precision).
double elliptic_k(double m);
double elliptic_e(double m);

// Curvature function F(rho) = [(kappa^2+1) E - 2 K] / [(kappa^2-1) E] of an ellipse ratio
// kappa = a/b >= 1, with modulus e^2 = 1 - 1/kappa^2.
double curvature_function_of_kappa(double kappa);

// Dimensionless contact parameters of a point contact with curvature difference F(rho)
// in [0, 1): the ellipse ratio kappa = a/b solving F(rho)(kappa) = F(rho), and
// a* = (2 kappa^2 E/pi)^(1/3), b* = (2 E/(pi kappa))^(1/3),
// delta* = (2 K/pi) (pi/(2 kappa^2 E))^(1/3).
struct ContactParameters {
  double kappa;
  double a_star;
  double b_star;
  double delta_star;
};
ContactParameters contact_parameters(double curvature_difference);

// Curvature sum (1/m) and difference of the ball-inner and ball-outer raceway contacts of
// a ball of diameter D in grooves of conformity f = r/D, gamma = D cos(alpha)/d_m.
struct BallContactCurvature {
  double sum;         // sum rho, 1/m
  double difference;  // F(rho), dimensionless
};
BallContactCurvature ball_inner_curvature(double ball_diameter, double inner_groove_radius,
                                          double pitch_diameter, double contact_angle);
BallContactCurvature ball_outer_curvature(double ball_diameter, double outer_groove_radius,
                                          double pitch_diameter, double contact_angle);

// Deflection constant of one steel ball-raceway contact, eq (21), in SI: N/m^1.5.
// Harris's constant 2.15e5 is for N, mm; it is converted here.
double ball_contact_constant(const BallContactCurvature& c);

// Deflection constant of one steel roller-raceway line contact, eq (22), in SI: N/m^(10/9).
// The paper's coefficient 7.86e4 (N, mm) is used.
double roller_contact_constant(double effective_length);

// Combined constant of two contacts in series, eq (23): K = (1/[(1/Ki)^(1/n) + (1/Ko)^(1/n)])^n.
double combined_constant(double k_inner, double k_outer, double n);

}  // namespace screwdyn::hertz
