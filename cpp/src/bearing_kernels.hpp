// The bearing kernels of eqs (20), (24)-(34), (37)-(39) on plain arrays (internal header).
//
// One definition of each formula, used by the public Bearing::evaluate (element angles of a
// given cage angle) and by the integrators' generalised force (element angles of the cage
// frame, displacement rotated into it; detail::generalised_force).  The kernels work on four
// rolling elements at a time in GCC vector extensions (one AVX2 register in the x86-64-v3
// clone of the generalised force, two SSE2 registers in the baseline one), without branches
// per element: an element that carries no load gets a zero load, and a group of four where
// none carries load is skipped.  Sums are kept per lane and added in a fixed order at the
// end, so a result depends on the inputs only (not on threads; the two clones differ in
// round-off only, by FMA contraction).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "screwdyn/hertz.hpp"
#include "screwdyn/types.hpp"

// Inlined into every caller, also into the multi-versioned generalised force (an out-of-line
// copy would be compiled for baseline x86-64 only).
#if defined(__GNUC__)
#define SCREWDYN_KERNEL inline __attribute__((always_inline))
#else
#define SCREWDYN_KERNEL inline
#endif

// Compiled twice by function multi-versioning (baseline x86-64 and x86-64-v3: AVX2, FMA),
// chosen once at load time by the CPU: the generalised force of the integrators and the
// public Bearing::evaluate, each with the kernels inlined.  The two versions differ in
// round-off only (FMA contracts a*b + c), never in the model.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__) && !defined(__clang__) && \
    !defined(SCREWDYN_NO_CLONES)
#define SCREWDYN_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SCREWDYN_CLONES
#endif

// The kernels' 32-byte vectors never cross a function boundary (every function here is
// inlined), so GCC's note that their ABI differs without AVX does not apply.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace screwdyn::kernels {

struct RollerData {
  int n;
  double K, rc;
  const double* c;  // cos psi_j
  const double* s;  // sin psi_j
};

struct BallData {
  int n, sets;
  double K, rc, A, As, Ac, rj, alpha0;
  const double* c;
  const double* s;
};

typedef double v4d __attribute__((vector_size(32)));
typedef std::int64_t v4i __attribute__((vector_size(32)));  // lane masks of v4d compares
typedef std::uint64_t v4u __attribute__((vector_size(32)));

SCREWDYN_KERNEL v4d load4(const double* p) {
  v4d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// the first `lanes` (1..4) values of p, the others `fill`
SCREWDYN_KERNEL v4d load_part(const double* p, int lanes, double fill) {
  // (no loop: GCC makes a loop of variable count a call of memcpy)
  return v4d{p[0], lanes > 1 ? p[1] : fill, lanes > 2 ? p[2] : fill, lanes > 3 ? p[3] : fill};
}
SCREWDYN_KERNEL v4d select(v4i mask, v4d a, v4d b) {  // mask ? a : b, lane by lane
  return mask ? a : b;
}

// lane by lane (compiled to one vector square root)
SCREWDYN_KERNEL v4d sqrt4(v4d x) {
  v4d r;
  for (int l = 0; l < 4; ++l) r[l] = std::sqrt(x[l]);
  return r;
}
// (v0 + v1) + (v2 + v3), by one shuffle and two additions
SCREWDYN_KERNEL double hsum(v4d v) {
  const v4d p = v + __builtin_shuffle(v, v4i{1, 0, 3, 2});  // v0 + v1, v1 + v0, v2 + v3, ..
  return p[0] + p[2];
}
SCREWDYN_KERNEL bool any(v4i m) {
  const v4i t = m | __builtin_shuffle(m, v4i{2, 3, 0, 1});
  return (t[0] | t[1]) != 0;
}
// lanes 0..lanes-1 set
SCREWDYN_KERNEL v4i first_lanes(int lanes) { return v4i{0, 1, 2, 3} < lanes; }

// x^(1/9) in four lanes: hertz::root9's algorithm lane by lane (the same exact exponent split
// k, r and the same floating-point operations on the mantissa, so the same bits).  The
// exponent is split in floating point (no integer division), the 2^(r/9) factor read per
// lane.  Valid for the lanes root9_odd does not flag (root9_v4 sends those to hertz::root9).
SCREWDYN_KERNEL v4d root9_v4_normal(v4d x) {
  v4u b;
  std::memcpy(&b, &x, sizeof b);
  const v4u E = b >> 52;  // biased exponent (x > 0)
  const v4u mb = (b & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;
  v4d m;
  std::memcpy(&m, &mb, sizeof m);
  const v4u eb = E | 0x4330000000000000ull;
  v4d ed;
  std::memcpy(&ed, &eb, sizeof ed);
  const v4d Ed = ed - 4503599627370496.0;  // biased exponent E, exact
  // k = floor(e / 9) with e = E - 1023, r = e - 9 k = 0..8: (e - 4) / 9 = k + (r - 4) / 9 is
  // within 4/9 of k, so rounding it to nearest (add and subtract 1.5 * 2^52) gives k.  The
  // product with the rounded 1/9 is off by < 1e-13, far inside the 1/18 margin: k is exact.
  const v4d xd = Ed * (1.0 / 9.0) - 1027.0 / 9.0;
  const v4d kd = (xd + 6755399441055744.0) - 6755399441055744.0;
  const v4d rd = (Ed - 1023.0) - 9.0 * kd;  // 0..8
  const v4d rb = rd + 4503599627370496.0;
  v4u ri;
  std::memcpy(&ri, &rb, sizeof ri);
  ri &= 0xFull;
  const v4d tr = {hertz::kTwoR9[ri[0]], hertz::kTwoR9[ri[1]], hertz::kTwoR9[ri[2]],
                  hertz::kTwoR9[ri[3]]};
  const v4d kb = kd + (1023.0 + 4503599627370496.0);
  v4u sb;
  std::memcpy(&sb, &kb, sizeof sb);
  sb = (sb & 0x7FFull) << 52;
  v4d sc;
  std::memcpy(&sc, &sb, sizeof sc);
  const v4d t = m - 1.5;
  v4d r = 1.04608141252547 +
          t * (0.07744794379172786 +
               t * (-0.02291739124917342 +
                    t * (0.010358249297533588 + t * -0.005127993556928344)));
  for (int it = 0; it < 2; ++it) {
    const v4d r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    r = (8.0 * r + m / r8) * (1.0 / 9.0);
  }
  return r * (sc * tr);
}
// The lanes root9_v4_normal does not cover: x outside the range of normal numbers, NaN, inf.
SCREWDYN_KERNEL v4i root9_odd(v4d x) {
  // biased exponent E < 23 or E > 2023 (and NaN: both compares false)
  return ~((x >= 0x1p-1000) & (x < 0x1p1001));
}
// x^(1/9) in four lanes, every x: odd lanes by hertz::root9.
SCREWDYN_KERNEL v4d root9_v4(v4d x) {
  v4d out = root9_v4_normal(x);
  const v4i odd = root9_odd(x);
  if (any(odd))
    for (int l = 0; l < 4; ++l)
      if (odd[l]) out[l] = hertz::root9(x[l]);
  return out;
}

// eq (37): deflection of the rollers at angles (c, s) of the cage frame, ring displacement
// (x, y) in that frame.
SCREWDYN_KERNEL v4d roller_deflection(double x, double y, v4d c, v4d s, double rc) {
  return x * c + y * s - rc;
}
// eq (20) with n = 10/9: the load of rollers of deflection dl > 0 (lanes without load are
// given a positive stand-in and masked by the caller); root = dl^(1/9).
template <class KT>
SCREWDYN_KERNEL v4d roller_law(KT K, v4d dl, v4d& root) {
  root = root9_v4(dl);
  return K * dl * root;
}
// eqs (24), (25), (20) with n = 3/2: the load of ball contacts whose curvature centres are
// sqrt(r2) apart (A unloaded); root = delta^(1/2), inv_aj = 1/sqrt(r2) for the direction
// cosines of eq (29).  A contact with delta <= 0 gets zero (NaN goes on).
template <class KT>
SCREWDYN_KERNEL v4d ball_law(KT K, KT A, v4d r2, v4d& root, v4d& inv_aj) {
  const v4d aj = sqrt4(r2);                           // eq (25)
  const v4d delta = aj - A;                           // eq (24)
  const v4d dp = select(delta <= 0.0, v4d{}, delta);  // (NaN goes on)
  root = sqrt4(dp);
  inv_aj = 1.0 / aj;
  return K * dp * root;
}

// Roller bearing, eqs (37)-(39) with Q = K delta^(10/9): load[0..1] and, when k is not
// null, kxx, kxy, kyy of -d load / d (x, y).  (x, y) in the frame of the angles c, s.
// Four rollers at a time without branches (an unloaded roller gets Q = 0); the sums are kept
// per lane (lane l holds the rollers l, l + 4, ...) and added at the end, in a fixed order.
template <bool Stiffness, bool Checked = false>
SCREWDYN_KERNEL void roller(const RollerData& b, double x, double y, double* load, double* k) {
  v4d fx{}, fy{}, kxx{}, kxy{}, kyy{};
  v4i odd{};  // lanes x^(1/9) of the fast path does not cover (then the checked path runs)
  // one group of four rollers; `exist`: the lanes that are rollers
  auto group = [&](v4d c, v4d s, v4i exist) __attribute__((always_inline)) {
    const v4d d = roller_deflection(x, y, c, s, b.rc);
    // loaded: delta > 0 (and NaN, which makes the load NaN), in the lanes that exist
    const v4i on = ~(d <= 0.0) & exist;
    if (!any(on)) return;
    const v4d dl = select(on, d, v4d{} + 1.0);
    v4d root;
    v4d q;
    if (Checked) {
      q = select(on, roller_law(b.K, dl, root), v4d{});
    } else {
      root = root9_v4_normal(dl);  // the law of roller_law, odd lanes flagged
      odd |= root9_odd(dl);
      q = select(on, b.K * dl * root, v4d{});
    }
    fx -= q * c;  // eq (38)
    fy -= q * s;  // eq (39)
    if (Stiffness) {
      const v4d dq = select(on, (10.0 / 9.0) * b.K * root, v4d{});
      kxx += dq * c * c;
      kxy += dq * c * s;
      kyy += dq * s * s;
    }
  };
  int j = 0;
  for (; j + 4 <= b.n; j += 4) group(load4(b.c + j), load4(b.s + j), ~v4i{});
  if (j < b.n)
    group(load_part(b.c + j, b.n - j, 0.0), load_part(b.s + j, b.n - j, 0.0),
          first_lanes(b.n - j));
  if (!Checked && any(odd)) return roller<Stiffness, true>(b, x, y, load, k);
  load[0] = hsum(fx);
  load[1] = hsum(fy);
  if (Stiffness) {
    k[0] = hsum(kxx);
    k[1] = hsum(kxy);
    k[2] = hsum(kyy);
  }
}

// Ball geometry of a group of four balls (cage-frame angles c, s; `exist`: the lanes that are
// balls): the axial and radial parts of the curvature-centre distance before the set's offset
// (eqs 26, 27) and the balls that can touch at all.
struct BallGroup {
  v4d dz, v;
  v4i base;
};
SCREWDYN_KERNEL BallGroup ball_group(const BallData& b, double x, double y, double z, double th,
                                     double ph, v4d c, v4d s, v4i exist) {
  BallGroup g;
  g.dz = z + b.rj * (th * s - ph * c);  // eq (26)
  const v4d dr = x * c + y * s - b.rc;  // eq (27)
  g.v = b.Ac + dr;
  // The inner race pushes a ball outwards: a contact has a positive radial component
  // (|loaded angle| < 90 degrees); a negative v is the inner ring moved away from this
  // ball, no contact (without this test a clearance larger than 2 A cos a0 made every ball
  // touch at rest).
  g.base = (g.v > 0.0) & exist;
  return g;
}
// the axial component u of contact set `Set` (0: +alpha0 side, 1: -alpha0 side)
template <int Set>
SCREWDYN_KERNEL v4d ball_u(const BallData& b, v4d dz) {
  return (Set == 0 ? b.As : -b.As) + dz;
}
// below this squared distance sqrt(u^2 + v^2) - A is negative whatever the rounding
SCREWDYN_KERNEL double ball_a2_clear(const BallData& b) { return b.A * b.A * (1.0 - 1e-12); }
// the contacts of a set that can carry load (r2 = u^2 + v^2)
// (sided: alpha0 != 0, a set at +-alpha0 is a raceway arc on one side of the groove)
template <int Set>
SCREWDYN_KERNEL v4i ball_on(const BallGroup& g, bool sided, v4d u, v4d r2, double a2_clear) {
  const v4i on = g.base & ~(r2 < a2_clear);  // else certainly no contact (NaN goes on)
  if (!sided) return on;
  return on & (Set == 0 ? (u > 0.0) : (u < 0.0));
}

// Ball bearing with one or two contact sets, eqs (24)-(34) with Q = K delta^(3/2): load
// [fx, fy, fz, mx, my] and, when Stiffness, the upper triangle of -d load / d disp in k
// (row-major 5x5, lower triangle untouched).  Four balls at a time without branches (a
// contact that carries no load gets zeros; a group of four where no contact of a set can
// carry load skips that set); sums per lane, added at the end in a fixed order.
template <bool Stiffness>
SCREWDYN_KERNEL void ball(const BallData& b, const double* d, double* load, double* k) {
  const double x = d[0], y = d[1], z = d[2], th = d[3], ph = d[4];
  v4d fx{}, fy{}, fz{}, mx{}, my{};
  // the upper triangle of K: (0,0) (0,1) (1,1) (2,2) (2,3) (2,4) (3,3) (3,4) (4,4) (0,2)
  // (0,3) (0,4) (1,2) (1,3) (1,4)
  v4d kc[15] = {};
  const double a2_clear = ball_a2_clear(b);
  const bool sided = b.alpha0 != 0.0;
  // one group of four balls; `exist`: the lanes that are balls
  auto group = [&](v4d c, v4d s, v4i exist) __attribute__((always_inline)) {
    const BallGroup g = ball_group(b, x, y, z, th, ph, c, s, exist);
    const v4d v = g.v;
    v4d fu{}, fv{}, huu{}, huv{}, hvv{};  // both sets of each ball
    // one contact set (its u and the contacts that can carry load)
    auto contact = [&](v4d u, v4d r2, v4i on) __attribute__((always_inline)) {
      if (!any(on)) return;
      v4d root, inv_aj;
      const v4d q = ball_law(b.K, b.A, select(on, r2, v4d{} + 1.0), root, inv_aj);
      const v4d nu = u * inv_aj, nv = v * inv_aj;  // sin, cos alpha_j, eq (29)
      fu += select(on, q * nu, v4d{});
      fv += select(on, q * nv, v4d{});
      if (Stiffness) {
        const v4d dq = 1.5 * b.K * root;
        const v4d qa = q * inv_aj;
        huu += select(on, dq * nu * nu + qa * (1.0 - nu * nu), v4d{});
        huv += select(on, (dq - qa) * nu * nv, v4d{});
        hvv += select(on, dq * nv * nv + qa * (1.0 - nv * nv), v4d{});
      }
    };
    {
      const v4d u = ball_u<0>(b, g.dz);
      const v4d r2 = u * u + v * v;
      contact(u, r2, ball_on<0>(g, sided, u, r2, a2_clear));
    }
    if (b.sets == 2) {
      const v4d u = ball_u<1>(b, g.dz);
      const v4d r2 = u * u + v * v;
      contact(u, r2, ball_on<1>(g, sided, u, r2, a2_clear));
    }
    fx -= fv * c;          // eq (30)
    fy -= fv * s;          // eq (31)
    fz -= fu;              // eq (32)
    mx -= b.rj * fu * s;   // eq (33)
    my += b.rj * fu * c;   // eq (34)
    if (Stiffness) {
      // K = sum Huu gu gu^T + Huv (gu gv^T + gv gu^T) + Hvv gv gv^T with
      // gu = [0, 0, 1, r s, -r c] (d u / d disp) and gv = [c, s, 0, 0, 0] (d v / d disp)
      const v4d gu3 = b.rj * s, gu4 = -b.rj * c;
      kc[0] += hvv * c * c;
      kc[1] += hvv * c * s;
      kc[2] += hvv * s * s;
      kc[3] += huu;
      kc[4] += huu * gu3;
      kc[5] += huu * gu4;
      kc[6] += huu * gu3 * gu3;
      kc[7] += huu * gu3 * gu4;
      kc[8] += huu * gu4 * gu4;
      kc[9] += huv * c;
      kc[10] += huv * c * gu3;
      kc[11] += huv * c * gu4;
      kc[12] += huv * s;
      kc[13] += huv * s * gu3;
      kc[14] += huv * s * gu4;
    }
  };
  int j = 0;
  for (; j + 4 <= b.n; j += 4) group(load4(b.c + j), load4(b.s + j), ~v4i{});
  if (j < b.n)
    group(load_part(b.c + j, b.n - j, 0.0), load_part(b.s + j, b.n - j, 0.0),
          first_lanes(b.n - j));
  load[0] = hsum(fx);
  load[1] = hsum(fy);
  load[2] = hsum(fz);
  load[3] = hsum(mx);
  load[4] = hsum(my);
  if (Stiffness) {
    static constexpr int slot[15] = {0, 1, 6, 12, 13, 14, 18, 19, 24, 2, 3, 4, 7, 8, 9};
    for (int i = 0; i < 15; ++i) k[slot[i]] += hsum(kc[i]);
  }
}

}  // namespace screwdyn::kernels
