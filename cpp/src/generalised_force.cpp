// The generalised bearing force of the integrators (the hot loop of every method).
//
// Compiled twice by function multi-versioning: for baseline x86-64 and for x86-64-v3 (AVX2,
// FMA), chosen once at load time by the CPU; the bearing kernels are inlined into each
// version, so a wheel built for any x86-64 runs the vector code where the CPU has it.  The
// two versions differ in round-off only (FMA contracts a*b + c), never in the model.
#include <cmath>

#include "bearing_kernels.hpp"
#include "rotor_system_detail.hpp"

namespace screwdyn::detail {

namespace {

// One body for the loads alone and for loads with stiffness (Stiffness: K is not null), each
// compiled into its own function, so the loads-only path carries no stiffness code.
template <bool Stiffness>
SCREWDYN_KERNEL Vec5 force(const RotorSystem& s, Workspace& w, const Vec5& q, Mat5* K) {
  // plain doubles (no Eigen temporaries in the hot loop): f = sum_k T_k^T load_k
  double f0 = 0.0, f1 = 0.0, f2 = 0.0, f3 = 0.0, f4 = 0.0;
  if (Stiffness) K->setZero();
  Mat5 kk;
  const auto& sup = s.supports();
  const std::size_t ns = sup.size();
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3], q4 = q[4];
  for (std::size_t k = 0; k < ns; ++k) {
    const double z = sup[k].position;
    // station displacement (eqs 46-48): x + z phi, y - z theta, z, theta, phi
    const double d0 = q0 + z * q4, d1 = q1 - z * q3;
    double* out = w.local[k].data();
    const int kind = w.kind[k];
    if (kind == Workspace::kOther) {
      Vec5 d;
      d << d0, d1, q2, q3, q4;
      sup[k].bearing->evaluate(d, w.trig[k], w.local[k], Stiffness ? &kk : nullptr);
    } else {
      // d' = T d with T = diag(R, 1, R), R = [[c, s], [-s, c]]: the station displacement in
      // the cage frame (x, y and the tilts turn together); loads back with T^T, stiffness
      // T^T K' T.
      const double c = w.cos_cage[k], sn = w.sin_cage[k];
      const Workspace::KernelParams& p = w.params[k];
      const double dp0 = c * d0 + sn * d1, dp1 = -sn * d0 + c * d1;
      if (kind == Workspace::kRoller) {
        const kernels::RollerData& kd = p.roller;
        double fl[2], kl[3];
        if (Stiffness)
          kernels::roller<true>(kd, dp0, dp1, fl, kl);
        else
          kernels::roller<false>(kd, dp0, dp1, fl, kl);
        out[0] = c * fl[0] - sn * fl[1];
        out[1] = sn * fl[0] + c * fl[1];
        out[2] = out[3] = out[4] = 0.0;
        if (Stiffness) {
          // R K' R^T of the 2x2 block, R = [[c, -s], [s, c]]
          const double a = kl[0], bxy = kl[1], e = kl[2];
          kk.setZero();
          kk(0, 0) = c * c * a - 2.0 * c * sn * bxy + sn * sn * e;
          kk(1, 1) = sn * sn * a + 2.0 * c * sn * bxy + c * c * e;
          kk(0, 1) = kk(1, 0) = c * sn * (a - e) + (c * c - sn * sn) * bxy;
        }
      } else {
        const kernels::BallData& kd = p.ball;
        const double dp[5] = {dp0, dp1, q2, c * q3 + sn * q4, -sn * q3 + c * q4};
        double fl[5];
        if (Stiffness) {
          double kl[25] = {};
          kernels::ball<true>(kd, dp, fl, kl);
          Mat5 kc;
          for (int i = 0; i < 5; ++i)
            for (int j = i; j < 5; ++j) kc(i, j) = kc(j, i) = kl[5 * i + j];
          Mat5 T = Mat5::Zero();
          T(0, 0) = T(1, 1) = T(3, 3) = T(4, 4) = c;
          T(0, 1) = T(3, 4) = sn;
          T(1, 0) = T(4, 3) = -sn;
          T(2, 2) = 1.0;
          kk.noalias() = T.transpose() * kc * T;
        } else {
          kernels::ball<false>(kd, dp, fl, nullptr);
        }
        out[0] = c * fl[0] - sn * fl[1];
        out[1] = sn * fl[0] + c * fl[1];
        out[2] = fl[2];
        out[3] = c * fl[3] - sn * fl[4];
        out[4] = sn * fl[3] + c * fl[4];
      }
    }
    // generalised force at the CG of the support load: T^T load (station_transpose)
    f0 += out[0];
    f1 += out[1];
    f2 += out[2];
    f3 += out[3] - z * out[1];
    f4 += out[4] + z * out[0];
    if (Stiffness) *K += station_congruence(z, kk);
  }
  Vec5 f;
  f << f0, f1, f2, f3, f4;
  return f;
}

}  // namespace

// (external linkage: the loader's resolver picks the clone)
SCREWDYN_CLONES Vec5 force_loads(const RotorSystem& s, Workspace& w, const Vec5& q) {
  return force<false>(s, w, q, nullptr);
}

SCREWDYN_CLONES Vec5 force_stiffness(const RotorSystem& s, Workspace& w, const Vec5& q,
                                     Mat5* K) {
  return force<true>(s, w, q, K);
}

Vec5 generalised_force(const RotorSystem& s, Workspace& w, const Vec5& q, Mat5* K) {
  return K ? force_stiffness(s, w, q, K) : force_loads(s, w, q);
}

}  // namespace screwdyn::detail
