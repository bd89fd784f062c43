// Internal to the engine: the exact integrals of eqs (7)-(12) along one helical line and
// the trapezoid weights of eq (16) in theta, shared by compression.cpp and
// compression_loads.cpp.
#pragma once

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

inline void add_segment(double* out, double pw, double R, double Rp, double kappa, const End& a,
                        const End& b) {
  const double S1 = b.is - a.is, C1 = b.ic - a.ic, Zs = b.izs - a.izs, Zc = b.izc - a.izc,
               Z0 = b.iz - a.iz;
  out[0] += -pw * (Rp * S1 + R * C1);
  out[1] += -pw * (R * S1 - Rp * C1);
  out[2] += -pw * kappa * R * Rp * Z0;
  out[3] += -pw * (kappa * R * R * Rp * S1 - (R * Zs - Rp * Zc));
  out[4] += -pw * ((Rp * Zs + R * Zc) - kappa * R * R * Rp * C1);
  out[5] += pw * R * Rp * Z0;
}

// Composite trapezoid (eqs 16-17) along z for one segment.
inline void add_segment_trap(double* out, double pw, double R, double Rp, double kappa,
                             double ga, double za, double zb, int m) {
  const double h = (zb - za) / m;
  for (int k = 0; k <= m; ++k) {
    const double z = za + k * h, g = ga + kappa * (z - za);
    const double s = std::sin(g), c = std::cos(g);
    const double wk = (k == 0 || k == m ? 0.5 : 1.0) * h * pw;
    out[0] += -wk * (Rp * s + R * c);
    out[1] += -wk * (R * s - Rp * c);
    out[2] += -wk * kappa * R * Rp;
    out[3] += -wk * (kappa * R * R * Rp * s - z * (R * s - Rp * c));
    out[4] += -wk * (z * (Rp * s + R * c) - kappa * R * R * Rp * c);
    out[5] += wk * R * Rp;
  }
}

}  // namespace screwdyn::detail
