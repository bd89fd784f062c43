// Internal to the engine: the exact integrals of eqs (7)-(12) along one helical line and
// the trapezoid weights of eq (16) in theta, shared by compression.cpp and
// compression_loads.cpp.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "screwdyn/profile.hpp"

namespace screwdyn::detail {

// Weights of the composite trapezoid rule (16)-(17) in theta over one periodic lobe table.
inline std::vector<double> trapezoid_weights(const Profile& p) {
  const int n = p.size();
  const auto& t = p.theta();
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) {
    const double tm = i > 0 ? t[i - 1] : t[n - 1] - p.pitch();
    const double tp = i < n - 1 ? t[i + 1] : t[0] + p.pitch();
    w[i] = 0.5 * (tp - tm);
  }
  return w;
}

// Endpoint terms of the exact z-integrals along a helical line (section angle gamma(z),
// d gamma/dz = kappa): [int s, int c, int z s, int z c, int 1, -]
struct End {
  double is, ic, izs, izc, iz;
};
inline End end_terms(double z, double s, double c, double kappa) {
  const double ik = 1.0 / kappa;  // (callers in hot loops inline their own)
  return End{-c * ik, s * ik, -z * c * ik + s * ik * ik, z * s * ik + c * ik * ik, z};
}

// The section coefficients of a table point in the paper's rule (eqs 12, 14, 16):
// b = {w R', w R, w kappa R R', w kappa R^2 R', w R R'} (compression_loads.cpp also has the
// polygon's).
inline std::array<double, 5> paper_coefficients(double w, double R, double Rp, double kappa) {
  return {w * Rp, w * R, w * kappa * R * Rp, w * kappa * R * R * Rp, w * R * Rp};
}

// Eqs (7)-(12) integrated exactly along one helical segment of a table point with section
// coefficients b (paper_coefficients or the polygon's) at pressure p, added to out.
inline void add_segment(double* out, double p, const double* b, const End& a,
                        const End& e) {
  const double S1 = e.is - a.is, C1 = e.ic - a.ic, Zs = e.izs - a.izs, Zc = e.izc - a.izc,
               Z0 = e.iz - a.iz;
  out[0] += -p * (b[0] * S1 + b[1] * C1);
  out[1] += -p * (b[1] * S1 - b[0] * C1);
  out[2] += -p * b[2] * Z0;
  out[3] += -p * (b[3] * S1 - (b[1] * Zs - b[0] * Zc));
  out[4] += -p * ((b[0] * Zs + b[1] * Zc) - b[3] * C1);
  out[5] += p * b[4] * Z0;
}

// Composite trapezoid (eqs 16-17) along z for one segment, m intervals.
inline void add_segment_trap(double* out, double p, const double* b, double kappa,
                             double ga, double za, double zb, int m) {
  const double h = (zb - za) / m;
  for (int k = 0; k <= m; ++k) {
    const double z = za + k * h, g = ga + kappa * (z - za);
    const double s = std::sin(g), c = std::cos(g);
    const double wk = (k == 0 || k == m ? 0.5 : 1.0) * h * p;
    out[0] += -wk * (b[0] * s + b[1] * c);
    out[1] += -wk * (b[1] * s - b[0] * c);
    out[2] += -wk * b[2];
    out[3] += -wk * (b[3] * s - z * (b[1] * s - b[0] * c));
    out[4] += -wk * (z * (b[0] * s + b[1] * c) - b[3] * c);
    out[5] += wk * b[4];
  }
}

}  // namespace screwdyn::detail
