#include "screwdyn/hertz.hpp"

#include <cmath>
#include <string>

#include "screwdyn/errors.hpp"
#include "screwdyn/types.hpp"

namespace screwdyn::hertz {

namespace {

void check_parameter(double m) {
  if (!(m >= 0.0 && m < 1.0))
    throw InvalidArgument("elliptic parameter m must lie in [0, 1), got " + detail::fmt(m));
}

}  // namespace

double elliptic_k(double m) {
  check_parameter(m);
  double a = 1.0, b = std::sqrt(1.0 - m);
  for (int i = 0; i < 64 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (a + b);
}

double elliptic_e(double m) {
  check_parameter(m);
  // AGM with the Legendre sum: E = K (1 - sum_n 2^(n-1) c_n^2), c_0^2 = m.
  double a = 1.0, b = std::sqrt(1.0 - m);
  double sum = 0.5 * m;
  double pow2 = 0.5;
  for (int i = 0; i < 64; ++i) {
    const double c = 0.5 * (a - b);
    pow2 *= 2.0;
    sum += pow2 * c * c;
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
    if (std::abs(c) <= 1e-17 * a) break;
  }
  const double k = kPi / (2.0 * a);
  return k * (1.0 - sum);
}

double curvature_function_of_kappa(double kappa) {
  if (!(kappa >= 1.0) || !std::isfinite(kappa))
    throw InvalidArgument("ellipse ratio kappa must be >= 1 and finite, got " +
                          detail::fmt(kappa));
  if (kappa == 1.0) return 0.0;
  const double m = 1.0 - 1.0 / (kappa * kappa);
  const double K = elliptic_k(m), E = elliptic_e(m);
  const double k2 = kappa * kappa;
  return ((k2 + 1.0) * E - 2.0 * K) / ((k2 - 1.0) * E);
}

ContactParameters contact_parameters(double fr) {
  if (!(fr >= 0.0 && fr < 1.0))
    throw InvalidArgument("curvature difference F(rho) must lie in [0, 1), got " +
                          detail::fmt(fr));
  double kappa = 1.0;
  if (fr > 0.0) {
    // F(rho)(kappa) increases monotonically from 0 at kappa = 1 towards 1; bracket and bisect
    // in log(kappa), then polish with a few secant steps.
    double lo = 0.0, hi = 1.0;
    while (curvature_function_of_kappa(std::exp(hi)) < fr) {
      lo = hi;
      hi *= 2.0;
      if (hi > 40.0)
        throw InvalidArgument("curvature difference F(rho) = " + detail::fmt(fr) +
                              " is too close to 1 for a Hertzian point contact");
    }
    for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
      const double mid = 0.5 * (lo + hi);
      if (curvature_function_of_kappa(std::exp(mid)) < fr)
        lo = mid;
      else
        hi = mid;
    }
    kappa = std::exp(0.5 * (lo + hi));
  }
  ContactParameters p{};
  p.kappa = kappa;
  const double m = 1.0 - 1.0 / (kappa * kappa);
  const double K = elliptic_k(m), E = elliptic_e(m);
  p.a_star = std::cbrt(2.0 * kappa * kappa * E / kPi);
  p.b_star = std::cbrt(2.0 * E / (kPi * kappa));
  p.delta_star = (2.0 * K / kPi) * std::cbrt(kPi / (2.0 * kappa * kappa * E));
  return p;
}

namespace {

BallContactCurvature make_curvature(double D, double f, double gamma_term) {
  // sum rho = (1/D)(4 - 1/f + g), F(rho) = (1/f + g)/(4 - 1/f + g) with g = 2 gamma/(1 - gamma)
  // for the inner and g = -2 gamma/(1 + gamma) for the outer raceway
  BallContactCurvature c{};
  const double s = 4.0 - 1.0 / f + gamma_term;
  c.sum = s / D;
  c.difference = (1.0 / f + gamma_term) / s;
  return c;
}

void check_ball(double D, double r, double dm, double alpha, const char* groove) {
  require_positive("ball_diameter", D);
  require_positive(groove, r);
  require_positive("pitch_diameter", dm);
  require_finite("contact_angle", alpha);
  if (!(r > 0.5 * D))
    throw InvalidArgument(std::string(groove) + " must exceed half the ball diameter (" +
                          detail::fmt(0.5 * D) + " m), got " + detail::fmt(r));
  if (!(dm > D))
    throw InvalidArgument("pitch_diameter must exceed ball_diameter " + detail::fmt(D) +
                          ", got " + detail::fmt(dm));
}

}  // namespace

BallContactCurvature ball_inner_curvature(double D, double ri, double dm, double alpha) {
  check_ball(D, ri, dm, alpha, "inner_groove_radius");
  const double gamma = D * std::cos(alpha) / dm;
  return make_curvature(D, ri / D, 2.0 * gamma / (1.0 - gamma));
}

BallContactCurvature ball_outer_curvature(double D, double ro, double dm, double alpha) {
  check_ball(D, ro, dm, alpha, "outer_groove_radius");
  const double gamma = D * std::cos(alpha) / dm;
  // Harris: inner Sum rho = (1/D)(4 - 1/f + 2g/(1-g)), outer (1/D)(4 - 1/f - 2g/(1+g)).
  return make_curvature(D, ro / D, -2.0 * gamma / (1.0 + gamma));
}

double ball_contact_constant(const BallContactCurvature& c) {
  if (!(c.sum > 0.0) || !std::isfinite(c.sum))
    throw InvalidArgument("curvature sum must be positive, got " + detail::fmt(c.sum));
  const double sum_per_mm = c.sum * 1e-3;
  const double delta_star = contact_parameters(c.difference).delta_star;
  const double k_mm = 2.15e5 / std::sqrt(sum_per_mm) / std::pow(delta_star, 1.5);  // N/mm^1.5
  return k_mm * std::pow(1e3, 1.5);
}

double roller_contact_constant(double effective_length) {
  require_positive("effective_length", effective_length);
  const double l_mm = effective_length * 1e3;
  const double k_mm = 7.86e4 * std::pow(l_mm, 8.0 / 9.0);  // N/mm^(10/9)
  return k_mm * std::pow(1e3, 10.0 / 9.0);
}

double combined_constant(double ki, double ko, double n) {
  require_positive("k_inner", ki);
  require_positive("k_outer", ko);
  require_positive("n", n);
  return std::pow(1.0 / (std::pow(1.0 / ki, 1.0 / n) + std::pow(1.0 / ko, 1.0 / n)), n);
}

}  // namespace screwdyn::hertz
