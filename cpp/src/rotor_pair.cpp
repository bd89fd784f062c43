#include "screwdyn/rotor_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "screwdyn/errors.hpp"
#include "screwdyn/types.hpp"

namespace screwdyn {

double MeshGeometry::male_pitch_radius() const {
  return center_distance * male_lobes / (male_lobes + female_lobes);
}
double MeshGeometry::female_pitch_radius() const {
  return center_distance * female_lobes / (male_lobes + female_lobes);
}

namespace {

double seg_dist2(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = ax + t * dx - px, ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

}  // namespace

double signed_distance(const Profile& p, double x, double y, double cap) {
  const double d = std::hypot(x, y);
  const double a = std::atan2(y, x);
  const double ra = p.radius_at(a);
  double red;
  const int i = p.locate(a, &red);
  const int n = p.size();
  const double P = p.pitch();
  // The nearest boundary point is no further than the radial gap, so its polar angle lies
  // within asin(gap/d) of the point's: scan every segment in that window.
  const double gap = std::abs(d - ra);
  const double g = std::min(gap, cap);
  const double win = d > g ? std::asin(g / d) : kPi;
  auto pt = [&](int j, double* px, double* py, double* ang) {
    const int q = ((j % n) + n) % n, s = (j - q) / n;
    const double t = p.theta()[q] + s * P;
    *ang = t;
    const double tt = t - (red - a);
    *px = p.radius()[q] * std::cos(tt);
    *py = p.radius()[q] * std::sin(tt);
  };
  double best = gap * gap;
  double ax, ay, ta, bx, by, tb;
  const int lim = std::min(2 * n, 200000);
  for (int j = i, c = 0; c < lim; ++j, ++c) {  // forward
    pt(j, &ax, &ay, &ta);
    pt(j + 1, &bx, &by, &tb);
    best = std::min(best, seg_dist2(x, y, ax, ay, bx, by));
    if (ta > red + win) break;
  }
  for (int j = i - 1, c = 0; c < lim; --j, ++c) {  // backward
    pt(j, &ax, &ay, &ta);
    pt(j + 1, &bx, &by, &tb);
    best = std::min(best, seg_dist2(x, y, ax, ay, bx, by));
    if (tb < red - win) break;
  }
  const double dist = std::sqrt(best);
  return d < ra ? -dist : dist;
}

double ray_entry(const Profile& p, double cx, double cy, double rotation, double ox, double oy,
                 double ux, double uy, double s0, double s1, int steps) {
  auto inside = [&](double s) {
    const double qx = ox + s * ux - cx, qy = oy + s * uy - cy;
    return std::hypot(qx, qy) < p.radius_at(std::atan2(qy, qx) - rotation);
  };
  if (!(s1 > s0)) return s1;
  // Clip the march to the circle that holds the body.
  const double R = p.max_radius();
  const double bx = ox - cx, by = oy - cy;
  const double b = bx * ux + by * uy, c = bx * bx + by * by - R * R;
  const double disc = b * b - c;
  if (disc <= 0) return s1;
  const double lo = std::max(s0, -b - std::sqrt(disc)), hi = std::min(s1, -b + std::sqrt(disc));
  if (!(hi > lo)) return s1;
  if (inside(lo)) return lo;
  const double h = (hi - lo) / steps;
  double prev = lo;
  for (int k = 1; k <= steps; ++k) {
    const double s = lo + k * h;
    if (inside(s)) {
      double a = prev, bb = s;
      for (int it = 0; it < 60 && bb - a > 1e-10 * std::abs(hi - lo); ++it) {
        const double m = 0.5 * (a + bb);
        if (inside(m)) bb = m; else a = m;
      }
      return bb;
    }
    prev = s;
  }
  return s1;
}

double max_interference(const Profile& male, const Profile& female, const MeshGeometry& g,
                        int n_rot) {
  if (n_rot < 1) throw InvalidArgument("n_rot must be positive, got " + std::to_string(n_rot));
  const double A = g.center_distance, ratio = g.ratio();
  const double period = 2 * kPi / g.male_lobes;
  double worst = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n_rot; ++k) {
    const double rho = period * k / n_rot, beta = -ratio * rho;
    for (int i = 0; i < male.size(); ++i) {  // male points against the female body
      const double t = male.theta()[i] + rho, r = male.radius()[i];
      const double x = r * std::cos(t) - A, y = r * std::sin(t);
      if (std::hypot(x, y) > female.max_radius()) continue;
      // into the female frame: rotate by -beta
      const double cb = std::cos(-beta), sb = std::sin(-beta);
      worst = std::max(worst, -signed_distance(female, cb * x - sb * y, sb * x + cb * y, 0.01 * female.max_radius()));
    }
    for (int i = 0; i < female.size(); ++i) {  // female points against the male body
      const double t = female.theta()[i] + beta, r = female.radius()[i];
      const double x = A + r * std::cos(t), y = r * std::sin(t);
      if (std::hypot(x, y) > male.max_radius()) continue;
      const double cr = std::cos(-rho), sr = std::sin(-rho);
      worst = std::max(worst, -signed_distance(male, cr * x - sr * y, sr * x + cr * y, 0.01 * male.max_radius()));
    }
  }
  return worst;
}

namespace {

// Distance along the female ray (from the female centre (A, 0), fixed angle gamma) to the
// male body of the symmetric circular profile at male rotation rho: the pitch disk of radius
// rm united with the lobe disks of radius r0 centred on it at 2*pi*j/Nm + rho.
double entry_male_body(double gamma, double rho, double A, double rm, double ar, double at,
                       int nm) {
  const double ux = std::cos(gamma), uy = std::sin(gamma);
  const double inf = std::numeric_limits<double>::infinity();
  // first s >= 0 on the ellipse centred at (cx, cy), semi-axes ar along e = (ex, ey), at across
  auto hit = [&](double cx, double cy, double ex, double ey, double a1, double a2) {
    const double ox = A - cx, oy = -cy;
    const double o1 = (ox * ex + oy * ey) / a1, o2 = (-ox * ey + oy * ex) / a2;
    const double u1 = (ux * ex + uy * ey) / a1, u2 = (-ux * ey + uy * ex) / a2;
    const double qa = u1 * u1 + u2 * u2, qb = o1 * u1 + o2 * u2, qc = o1 * o1 + o2 * o2 - 1.0;
    const double disc = qb * qb - qa * qc;
    if (disc < 0) return inf;
    const double s1 = (-qb - std::sqrt(disc)) / qa, s2 = (-qb + std::sqrt(disc)) / qa;
    if (s2 < 0) return inf;
    return std::max(s1, 0.0);
  };
  double s = hit(0.0, 0.0, 1.0, 0.0, rm, rm);
  for (int j = 0; j < nm; ++j) {
    const double a = 2 * kPi * j / nm + rho, ex = std::cos(a), ey = std::sin(a);
    s = std::min(s, hit(rm * ex, rm * ey, ex, ey, ar, at));
  }
  return s;
}

}  // namespace

GeneratedPair generate_symmetric_circular(int nm, int nf, double A, double r0, int n,
                                          double aspect) {
  if (nm < 2 || nm > 32)
    throw InvalidArgument("male_lobes must be between 2 and 32, got " + std::to_string(nm));
  if (nf < 2 || nf > 32)
    throw InvalidArgument("female_lobes must be between 2 and 32, got " + std::to_string(nf));
  require_positive("center_distance", A);
  if (n < 16 || n > 200000)
    throw InvalidArgument("points_per_lobe must be between 16 and 200000, got " +
                          std::to_string(n));
  const MeshGeometry g{nm, nf, A};
  const double r1 = g.male_pitch_radius(), r2 = g.female_pitch_radius();
  if (!(r0 > 0)) r0 = 0.3 * 2 * kPi * A / (nm + nf);
  require_finite("lobe_radius", r0);
  if (!(aspect >= 0.3 && aspect <= 1.5))
    throw InvalidArgument("lobe_aspect must be between 0.3 and 1.5, got " + detail::fmt(aspect));
  // Lobe: ellipse centred on the pitch circle, semi-axes r0 (radial) and at = aspect*r0
  // (tangential; aspect 1 is the circle).  Where it crosses the pitch circle: cos(chi_e) is
  // the root in [-1, 0] of (ar^2 - at^2) c^2 + 2 r1 ar c + at^2 = 0.
  const double ar = r0, at = aspect * r0;
  double ce;
  if (std::abs(ar - at) < 1e-12 * ar) {
    ce = -at * at / (2 * r1 * ar);
  } else {
    const double qa = ar * ar - at * at, qb = 2 * r1 * ar, qc = at * at;
    ce = (-qb + std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc))) / (2 * qa);
  }
  ce = std::clamp(ce, -1.0, 1.0);
  const double chi_e = std::acos(ce);
  const double beta_m = std::atan2(at * std::sin(chi_e), r1 + ar * std::cos(chi_e));
  const double beta_e = beta_m * r1 / r2;  // the groove's half-width on the female pitch circle
  const double rmax = 2 * r1 * std::sin(0.45 * kPi / std::max(nm, nf));
  if (!(beta_m < 0.9 * kPi / nm) || !(beta_e < 0.9 * kPi / nf))
    throw InvalidArgument("lobe_radius " + detail::fmt(r0) +
                          " m is too large for this lobe combination and centre distance "
                          "(a lobe or groove would fill its whole pitch); keep it below about " +
                          detail::fmt(rmax) + " m");
  // Male: pitch disk united with lobe circles of radius r0 centred on the pitch circle.  The
  // lobe is sampled evenly along its circle (uneven in polar angle), corners included; the
  // root evenly in polar angle.
  const int nl = n / 2;
  std::vector<double> tm(n), rm(n);
  for (int i = 0; i < n; ++i) {
    if (i <= nl) {
      const double ch = -chi_e + 2 * chi_e * i / nl;
      const double x = r1 + ar * std::cos(ch), y = at * std::sin(ch);
      tm[i] = std::atan2(y, x);
      rm[i] = std::max(r1, std::hypot(x, y));
    } else {
      tm[i] = beta_m + (2 * kPi / nm - 2 * beta_m) * (i - nl) / (n - nl);
      rm[i] = r1;
    }
  }
  tm[0] = -beta_m, tm[nl] = beta_m, rm[0] = rm[nl] = r1;
  // Female: the envelope of the male body over the meshing, in polar form, capped by its
  // pitch circle: R_f(a) = min over rho of the distance from the female centre along the ray
  // at a + beta(rho) to the male body.  The minimiser is the seal angle of the point.
  const int ng = n / 2;
  const double bw = std::min(1.2 * beta_e, 0.95 * kPi / nf);
  std::vector<double> tf(n), rf(n), sweep(n, std::nan("")), sweep_gap(n, std::nan(""));
  const double ratio = g.ratio();
  const double cw = 0.6;  // clustering of the groove points towards its edges
  const double gw = std::asin(std::min(1.0, (r1 + r0) / A)) + 2e-2;
  for (int i = 0; i < n; ++i) {
    if (i < ng) {
      const double u = -1.0 + 2.0 * i / ng;
      tf[i] = kPi + bw * ((1 - cw) * u + cw * std::sin(0.5 * kPi * u));
    } else {
      tf[i] = kPi + bw + (2 * kPi / nf - 2 * bw) * (i - ng) / (n - ng);
    }
    const double t = tf[i];
    // female ray at fixed angle t + beta, beta = -ratio*rho; window |t + beta - pi| < gw
    auto f = [&](double rho) { return entry_male_body(t - ratio * rho, rho, A, r1, ar, at, nm); };
    const int ns = 96;
    const double rc = (t - kPi) / ratio;
    const double lo = rc - gw / ratio, hi = rc + gw / ratio, h = (hi - lo) / ns;
    double best = std::numeric_limits<double>::infinity(), brho = rc;
    for (int k = 0; k <= ns; ++k) {
      const double v = f(lo + k * h);
      if (v < best) best = v, brho = lo + k * h;
    }
    double a = brho - h, b = brho + h;
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - gr * (b - a), d = a + gr * (b - a), fc = f(c), fd = f(d);
    for (int it = 0; it < 48; ++it) {
      if (fc < fd) b = d, d = c, fd = fc, c = b - gr * (b - a), fc = f(c);
      else a = c, c = d, fc = fd, d = a + gr * (b - a), fd = f(d);
    }
    const double rr = 0.5 * (a + b), fr = f(rr);
    if (fr < best) best = fr, brho = rr;
    rf[i] = std::min(r2, best);
    sweep[i] = brho;
    sweep_gap[i] = best - rf[i];
  }
  return GeneratedPair{Profile(std::move(tm), std::move(rm), nm),
                       Profile(std::move(tf), std::move(rf), nf), r0, std::move(sweep),
                       std::move(sweep_gap)};
}

}  // namespace screwdyn
