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

// K += M^T k M for a roller or ball support, M = T_c S: S the station map of eqs (46)-(48)
// (x + z phi, y - z theta, z, theta, phi), T_c = diag(R, 1, R) the turn into the cage frame
// (R = [[c, s], [-s, c]]); k the support's stiffness in its cage frame, symmetric, its upper
// triangle in the row-major k[25], nonzero only in its first n rows and columns (2: roller,
// 5: ball).  The same product as T^T (T_c^T k T_c) T by dense 5x5 matrices, from the columns
// of M (at most four nonzeros each): 98 multiply-adds for a ball and 40 for a roller instead
// of 500 and 250 (the sums in another order: round-off only).
template <int N>
SCREWDYN_KERNEL void add_support_stiffness(Mat5& K, const double* k, double c, double sn,
                                           double z) {
  // column j of M: rows row[j][0..cnt[j]) with values val[j][..]
  static constexpr int row[5][4] = {{0, 1}, {0, 1}, {2}, {0, 1, 3, 4}, {0, 1, 3, 4}};
  static constexpr int cnt[5] = {2, 2, 1, 4, 4};
  const double val[5][4] = {{c, -sn},
                            {sn, c},
                            {1.0},
                            {-z * sn, -z * c, c, -sn},
                            {z * c, -z * sn, sn, c}};
  auto kk = [k](int a, int b) { return a <= b ? k[5 * a + b] : k[5 * b + a]; };
  double P[N][5];  // k M, rows 0..N-1 (the others are zero)
#pragma GCC unroll 5
  for (int j = 0; j < 5; ++j)
#pragma GCC unroll 5
    for (int i = 0; i < N; ++i) {
      double acc = 0.0;
#pragma GCC unroll 4
      for (int t = 0; t < cnt[j]; ++t)
        if (row[j][t] < N) acc += kk(i, row[j][t]) * val[j][t];
      P[i][j] = acc;
    }
#pragma GCC unroll 5
  for (int i = 0; i < 5; ++i)
#pragma GCC unroll 5
    for (int j = i; j < 5; ++j) {
      double acc = 0.0;
#pragma GCC unroll 4
      for (int t = 0; t < cnt[i]; ++t)
        if (row[i][t] < N) acc += val[i][t] * P[row[i][t]][j];
      K(i, j) += acc;
      if (j != i) K(j, i) += acc;
    }
}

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
          const double k2[25] = {kl[0], kl[1], 0, 0, 0, 0, kl[2]};  // upper triangle, 2x2
          add_support_stiffness<2>(*K, k2, c, sn, z);
        }
      } else {
        const kernels::BallData& kd = p.ball;
        const double dp[5] = {dp0, dp1, q2, c * q3 + sn * q4, -sn * q3 + c * q4};
        double fl[5];
        if (Stiffness) {
          double kl[25] = {};
          kernels::ball<true>(kd, dp, fl, kl);
          add_support_stiffness<5>(*K, kl, c, sn, z);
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
    if (Stiffness && kind == Workspace::kOther) *K += station_congruence(z, kk);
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
