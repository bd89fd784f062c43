// C++ unit tests of the bearing models (each names its oracle).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "bearing_kernels.hpp"  // cpp/src: the four-lane root
#include "screwdyn/bearing.hpp"
#include "screwdyn/cases.hpp"
#include "screwdyn/errors.hpp"
#include "screwdyn/hertz.hpp"

using namespace screwdyn;

namespace {
// The Table 1 bearings (screwdyn/config/paper1997.toml through the C++ preset)
BallBearing qj205(bool four = true) { return paper1997_qj205(four); }
RollerBearing nu205(double rc = 0.0) { return paper1997_nu205(rc); }
// A QJ205 with some of its values replaced (for the input checks)
BallBearing qj205_with(double inner_groove_radius, double contact_angle, double rc = 0.0) {
  const BallBearing q = paper1997_qj205();
  return BallBearing(q.n_elements(), q.element_diameter(), q.pitch_diameter(),
                     inner_groove_radius, q.outer_groove_radius(), contact_angle, rc, true);
}
}  // namespace

TEST_CASE("elliptic integrals: closed-form values") {
  // Oracle: K(0) = E(0) = pi/2; K(1/2) = Gamma(1/4)^2 / (4 sqrt(pi)).
  CHECK(hertz::elliptic_k(0.0) == doctest::Approx(kPi / 2).epsilon(1e-15));
  CHECK(hertz::elliptic_e(0.0) == doctest::Approx(kPi / 2).epsilon(1e-15));
  const double g = std::tgamma(0.25);
  CHECK(hertz::elliptic_k(0.5) == doctest::Approx(g * g / (4 * std::sqrt(kPi))).epsilon(1e-14));
  CHECK_THROWS_AS(hertz::elliptic_k(1.0), InvalidArgument);
}

TEST_CASE("delta* against Harris's table") {
  // Oracle: Harris's table of dimensionless contact parameters.
  CHECK(hertz::contact_parameters(0.9099).delta_star == doctest::Approx(0.6636).epsilon(2e-3));
  CHECK(hertz::contact_parameters(0.5916).delta_star == doctest::Approx(0.9077).epsilon(2e-3));
  CHECK_THROWS_AS(hertz::contact_parameters(1.0), InvalidArgument);
}

TEST_CASE("stiffness equals the finite-difference Jacobian") {
  // Oracle: central differences of loads() (truncation ~1e-8 relative).
  const BallBearing b = qj205();
  const RollerBearing r = nu205();
  Vec5 d;
  d << 4e-6, -2e-6, 3e-6, 2e-5, -1e-5;
  for (const Bearing* br : {static_cast<const Bearing*>(&b), static_cast<const Bearing*>(&r)}) {
    const Mat5 k = br->stiffness(d, 0.3);
    const double scale = k.cwiseAbs().maxCoeff();
    for (int j = 0; j < 5; ++j) {
      const double h = (j < 3 ? 1e-6 : 1e-5) * 1e-4;
      Vec5 e = Vec5::Zero();
      e[j] = h;
      const Vec5 col = -(br->loads(d + e, 0.3) - br->loads(d - e, 0.3)) / (2 * h);
      for (int i = 0; i < 5; ++i) CHECK(std::abs(col[i] - k(i, j)) <= 1e-5 * scale);
    }
  }
}

TEST_CASE("zero displacement, zero clearance: zero load") {
  // Oracle: eqs (24) and (37).
  CHECK(qj205().loads(Vec5::Zero(), 0.0).norm() == 0.0);
  CHECK(nu205().loads(Vec5::Zero(), 0.0).norm() == 0.0);
}

TEST_CASE("Stribeck constant, line contact") {
  // Oracle: Qmax = 4.08 Fr / Z for many rollers, zero clearance (Harris).
  RollerBearing b(160, 1e-3, 2e-3, 0.2, 0.0);
  Vec5 f = Vec5::Zero();
  f[0] = 2e3;
  const Vec5 d = b.static_displacement(f);
  CHECK(b.element_loads(d, 0.0).maxCoeff() / (2e3 / 160) == doctest::Approx(4.08).epsilon(3e-3));
}

TEST_CASE("bad input throws InvalidArgument naming the argument") {
  try {
    RollerBearing(12, -1e-3, 6.5e-3, 39e-3);
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(std::string(e.what()).find("roller_diameter") != std::string::npos);
  }
  CHECK_THROWS_AS(RollerBearing(2, 6.5e-3, 6.5e-3, 39e-3), InvalidArgument);
  CHECK_THROWS_AS(qj205_with(3e-3, 0.6), InvalidArgument);
  CHECK_THROWS_AS(qj205_with(qj205().inner_groove_radius(), std::nan("")), InvalidArgument);
  Vec5 bad = Vec5::Zero();
  bad[2] = std::nan("");
  CHECK_THROWS_AS(qj205().loads(bad, 0.0), InvalidArgument);
}

TEST_CASE("root9 is x^(1/9) to within a few ulp") {
  // Oracle: the defining equation y^9 = x, with y^9 evaluated in double-double arithmetic
  // (error-free products by fma, ~1e-31 relative), so a relative error d of y shows as 9 d in
  // y^9 -- over 1e-300..1e300 and the deflection range 1e-12..1e-2 m, plus the exact powers
  // 2^(9j) and the fall-backs.  (Not long double: valgrind computes it in double precision.)
  struct DD {
    double hi, lo;
  };
  auto mul = [](DD a, DD b) {
    const double p = a.hi * b.hi;
    const double e = std::fma(a.hi, b.hi, -p) + (a.hi * b.lo + a.lo * b.hi);
    const double sum = p + e;
    return DD{sum, e - (sum - p)};
  };
  double worst = 0.0;
  std::uint64_t state = 12345;
  for (int i = 0; i < 50000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
    for (double lg : {-300.0 + 600.0 * u, -12.0 + 10.0 * u}) {
      const double x = std::pow(10.0, lg), y = hertz::root9(x);
      const DD y1{y, 0.0}, y2 = mul(y1, y1), y4 = mul(y2, y2), y8 = mul(y4, y4), y9 = mul(y8, y1);
      const double rel = ((y9.hi - x) + y9.lo) / x;
      worst = std::max(worst, std::abs(rel) / 9.0);
    }
  }
  CHECK(worst < 2.5 * 2.220446049250313e-16);
  for (int j = -30; j <= 30; ++j) CHECK(hertz::root9(std::ldexp(1.0, 9 * j)) == std::ldexp(1.0, j));
  CHECK(hertz::root9(1e-310) == std::pow(1e-310, 1.0 / 9.0));  // subnormal: std::pow
  CHECK(hertz::root9(0.0) == 0.0);
}

TEST_CASE("root9 in four lanes gives the scalar root9's bits") {
  // Oracle: hertz::root9, the scalar routine (tested against y^9 = x above).  Shares the
  // algorithm, so this checks the four-lane version (k = floor(e / 9) by a multiplication
  // instead of integer division, the per-lane table read, the fall-back lanes), not the
  // accuracy.  Both compiled here for baseline x86-64 (no FMA contraction).
  std::uint64_t state = 777;
  std::vector<double> xs = {0.0, 1e-310, 5e-324, 1e-300, 1e300, 1.0, 2.0, 512.0,
                            std::numeric_limits<double>::infinity(), std::nan("")};
  for (int j = -40; j <= 40; ++j) xs.push_back(std::ldexp(1.0, j));  // every remainder r
  for (int i = 0; i < 20000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    xs.push_back(std::pow(10.0, i % 2 ? -300.0 + 600.0 * u : -12.0 + 10.0 * u));
  }
  int mismatches = 0;
  for (std::size_t i = 0; i + 4 <= xs.size(); i += 4) {
    const kernels::v4d x = {xs[i], xs[i + 1], xs[i + 2], xs[i + 3]};
    const kernels::v4d y = kernels::root9_v4(x);
    for (int l = 0; l < 4; ++l) {
      const double ref = hertz::root9(xs[i + l]);
      if (!(std::isnan(ref) ? std::isnan(y[l]) : y[l] == ref)) ++mismatches;
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("clearance: slack at the centre up to the groove conformity limit, refused beyond") {
  // Oracle: clearance geometry -- no contact at zero displacement for any allowed r_c; the
  // limit (r_i + r_o - D) cos(a0) computed by hand.  Regression of issue #17 (r_c > 1.48e-4 m
  // made a QJ205 stiff at the centre).
  const BallBearing q = qj205();
  const double a0 = q.nominal_contact_angle();
  const double limit =
      (q.inner_groove_radius() + q.outer_groove_radius() - q.element_diameter()) * std::cos(a0);
  for (int i = 0; i <= 8; ++i) {
    const double rc = limit * (1.0 - 1e-9) * i / 8.0;
    for (bool four : {true, false}) {
      const BallBearing b = paper1997_qj205(four, rc);
      CHECK(b.stiffness(Vec5::Zero(), 0.0).cwiseAbs().maxCoeff() == 0.0);
      CHECK(b.loads(Vec5::Zero(), 0.3).cwiseAbs().maxCoeff() == 0.0);
    }
  }
  CHECK_THROWS_AS(paper1997_qj205(true, limit * 1.000001), InvalidArgument);
  CHECK_THROWS_AS(paper1997_qj205(true, 1e-3), InvalidArgument);
}

namespace {
// A scalar transcription of eqs (24)-(34) and (37)-(39) (the oracle of the test below): one
// element at a time, one branch per contact, no lanes, no masks.  It shares the equations
// with the kernels, not their four-lane code (groups, tails, masks, skipped groups, sums).
Vec5 scalar_loads(const Bearing& b, const Vec5& d, double cage) {
  ElementTrig t;
  b.element_trig(cage, t);
  Vec5 f = Vec5::Zero();
  const double K = b.deflection_constant(), rc = b.radial_clearance();
  if (const auto* rb = dynamic_cast<const RollerBearing*>(&b)) {
    (void)rb;
    for (int j = 0; j < b.n_elements(); ++j) {
      const double delta = d[0] * t.c[j] + d[1] * t.s[j] - rc;  // eq (37)
      if (!(delta > 0.0)) continue;
      const double q = K * std::pow(delta, 10.0 / 9.0);  // eq (20)
      f[0] -= q * t.c[j];                                // eq (38)
      f[1] -= q * t.s[j];                                // eq (39)
    }
    return f;
  }
  const auto& bb = dynamic_cast<const BallBearing&>(b);
  const double A = bb.curvature_centre_distance(), As = bb.axial_offset(),
               Ac = bb.radial_offset(), rj = bb.inner_centre_radius();
  const bool sided = bb.nominal_contact_angle() != 0.0;
  for (int j = 0; j < b.n_elements(); ++j) {
    const double c = t.c[j], s = t.s[j];
    const double dz = d[2] + rj * (d[3] * s - d[4] * c);  // eq (26)
    const double v = Ac + d[0] * c + d[1] * s - rc;       // eq (27)
    if (!(v > 0.0)) continue;
    for (int set = 0; set < bb.n_sets(); ++set) {
      const double u = (set == 0 ? As : -As) + dz;
      if (sided && !(set == 0 ? u > 0.0 : u < 0.0)) continue;
      const double aj = std::hypot(u, v);  // eq (25)
      const double delta = aj - A;         // eq (24)
      if (!(delta > 0.0)) continue;
      const double q = K * std::pow(delta, 1.5);
      const double fu = q * u / aj, fv = q * v / aj;  // eq (29)
      f[0] -= fv * c;                                 // eqs (30)-(34)
      f[1] -= fv * s;
      f[2] -= fu;
      f[3] -= rj * fu * s;
      f[4] += rj * fu * c;
    }
  }
  return f;
}
}  // namespace

TEST_CASE("four-lane kernels agree with a scalar transcription of eqs (24)-(39)") {
  // Oracle: scalar_loads above (shares the equations, not the vector code).  Element counts
  // with every tail (1, 2, 3 lanes and none), one and two contact sets, angular and radial
  // contact, with and without clearance; random displacements that load some elements.
  const BallBearing q = qj205();
  std::vector<std::shared_ptr<Bearing>> bs;
  for (int n : {5, 9, 12, 13, 14}) {
    bs.push_back(std::make_shared<RollerBearing>(n, 6.5e-3, 7e-3, 38.5e-3, 20e-6));
    for (double a : {0.0, 0.3})
      for (bool four : {false, true})
        if (!(four && a == 0.0))
          bs.push_back(std::make_shared<BallBearing>(n, q.element_diameter(), q.pitch_diameter(),
                                                     q.inner_groove_radius(),
                                                     q.outer_groove_radius(), a, 5e-6, four));
  }
  std::uint64_t state = 12345;
  auto uniform = [&state]() {  // xorshift, deterministic
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  int loaded = 0;
  for (const auto& b : bs)
    for (int trial = 0; trial < 40; ++trial) {
      Vec5 d;
      for (int i = 0; i < 3; ++i) d[i] = (2.0 * uniform() - 1.0) * 60e-6;
      for (int i = 3; i < 5; ++i) d[i] = (2.0 * uniform() - 1.0) * 2e-3;
      const double cage = 6.283185307179586 * uniform();
      const Vec5 ref = scalar_loads(*b, d, cage);
      const Vec5 got = b->loads(d, cage);
      const double scale = std::max(ref.head<3>().cwiseAbs().maxCoeff(), 1e-30);
      for (int i = 0; i < 5; ++i)
        CHECK(std::abs(got[i] - ref[i]) <= 1e-12 * scale * (i < 3 ? 1.0 : 0.05));
      if (ref.head<3>().cwiseAbs().maxCoeff() > 0.0) ++loaded;
    }
  CHECK(loaded > static_cast<int>(bs.size()) * 20);  // the test is not vacuous
}
