// Internals shared by the integrators of RotorSystem (not part of the public API).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "bearing_kernels.hpp"
#include "screwdyn/rotor_system.hpp"

namespace screwdyn::detail {

// Displacement at axial station z from the CG state: x + z phi, y - z theta (eqs 46-48).
inline Vec5 station(double z, const Vec5& q) {
  Vec5 d;
  d << q[0] + z * q[4], q[1] - z * q[3], q[2], q[3], q[4];
  return d;
}
// Generalised force at the CG of a load f acting at station z: T^T f.
inline Vec5 station_transpose(double z, const Vec5& f) {
  Vec5 g;
  g << f[0], f[1], f[2], f[3] - z * f[1], f[4] + z * f[0];
  return g;
}
// T^T K T.
inline Mat5 station_congruence(double z, const Mat5& k) {
  Mat5 T = Mat5::Identity();
  T(0, 4) = z;
  T(1, 3) = -z;
  return T.transpose() * k * T;
}

// Per-run state of the bearing evaluations.  Roller and ball bearings are evaluated in the
// frame that turns with their cage (the element angles there are the constant 2 pi j / Z, the
// displacement is rotated into it and the loads back), so a new time costs cos and sin of the
// cage angles only; other supports (Bearing subclasses the kernels do not know) get their
// element angles and a virtual call.
struct Workspace {
  enum Kind { kRoller, kBall, kOther };
  std::vector<int> kind;
  // constants of the roller and ball kernels (no virtual calls per evaluation)
  struct KernelParams {
    kernels::RollerData roller{};  // of a kRoller support
    kernels::BallData ball{};      // of a kBall support
  };
  std::vector<KernelParams> params;
  std::vector<double> cos_cage, sin_cage;  // of each support's cage angle at `time`
  // Element angles at `time`: of kOther supports always, of all when `all_trig` (for callers
  // that read them: energy, damping).
  std::vector<ElementTrig> trig;
  bool all_trig = true;
  bool any_trig = true;  // all_trig or a kOther support: fill_trig has work
  // same_as[k] = an earlier support with the same bearing and cage angle (its angles are
  // reused) or -1
  std::vector<int> same_as;
  std::vector<Vec5> local;
  double time = 0.0;
  // fixed-step advance: the cage trig of step n is that of step n-1 turned by omega_c h
  std::vector<double> cos_step, sin_step;
  double step_h = 0.0;
  long step_n = -1;
  void init(const RotorSystem& s, bool all_trig = true);
  void set_time(const RotorSystem& s, double t);
  // set_time(s, n h) for consecutive n: cage angles by rotation, re-seeded with cos/sin of
  // the exact angle every 1024 steps (the rotation's round-off stays below 1e-13 rad)
  void step_to(const RotorSystem& s, long n, double h);
};

Vec5 generalised_force(const RotorSystem& s, Workspace& w, const Vec5& q, Mat5* K);

// A quick sufficient test that RotorSystem::check_divergence passes, built once per run: the
// same three tests (a finite state, no drift beyond max_displacement, no support whose
// deflection bound exceeds its clearance plus max_deflection_ratio of its element diameter)
// with upper bounds that need no square root and, for roller and ball bearings, no virtual
// call: Bearing::deflection_bound_l1 for Bearing::deflection_bound, a bound of every
// station's drift by the largest station distance.  When it says no, the caller runs
// check_divergence, which decides (so a run fails exactly where it failed before).
class DivergenceGuard {
 public:
  DivergenceGuard(const RotorSystem& s, const SimulationOptions& o);
  // true: check_divergence(t, q, v, o) certainly passes
  bool clear(const Vec5& q, const Vec5& v) const {
    for (int i = 0; i < 5; ++i)
      if (!(std::abs(q[i]) <= kHuge && std::abs(v[i]) <= kHuge)) return false;
    const double tilt = std::abs(q[3]) + std::abs(q[4]);
    if (max_displacement_ > 0.0) {
      const double xy = std::max(std::abs(q[0]), std::abs(q[1])) + zmax_ * tilt;
      if (std::max(xy, std::abs(q[2])) * kMargin > max_displacement_) return false;
    }
    for (const Support& s : supports_) {
      const Vec5 d = station(s.z, q);
      if (s.plain ? s.bearing->deflection_bound_l1(d) * kMargin > s.threshold
                  : s.bearing->deflection_bound(d) > s.threshold)
        return false;
    }
    return true;
  }

 private:
  static constexpr double kHuge = 1.7976931348623157e308;  // finite
  static constexpr double kMargin = 1.0 + 1e-12;           // covers the bounds' round-off
  struct Support {
    double z, threshold;
    const Bearing* bearing;
    bool plain;  // keeps Bearing::deflection_bound (roller, ball): its l1 form, no virtual call
  };
  std::vector<Support> supports_;
  double zmax_ = 0.0, max_displacement_ = 0.0;
};

// Each support's load on the rotor with its viscous part, -C_k (station velocity), added
// (a copy of local when the run is damped, local itself otherwise).
inline const std::vector<Vec5>& with_damping(const RotorSystem& s, const DampingMatrices& c,
                                             const std::vector<Vec5>& local, const Vec5& v,
                                             std::vector<Vec5>& scratch) {
  if (!c.any) return local;
  scratch = local;
  for (std::size_t k = 0; k < scratch.size(); ++k)
    if (c.support_active[k]) scratch[k] -= c.support[k] * station(s.supports()[k].position, v);
  return scratch;
}

// Appends samples to a SimulationResult, growing when needed and trimming at the end.
static_assert(RowMatrix::IsRowMajor, "Recorder::push copies rows");
class Recorder {
 public:
  Recorder(SimulationResult& r, long capacity, int n_supports)
      : r_(r), ns_(n_supports), cap_(std::max<long>(capacity, 1)) {
    r_.time.reserve(static_cast<std::size_t>(cap_));
    r_.displacement.resize(cap_, 5);
    r_.velocity.resize(cap_, 5);
    r_.bearing_loads.resize(cap_, 5 * ns_);
  }
  void push(double t, const Vec5& q, const Vec5& v, const std::vector<Vec5>& local) {
    if (n_ == cap_) grow();
    r_.time.push_back(t);
    // row-major rows: plain copies
    std::memcpy(r_.displacement.data() + 5 * n_, q.data(), 5 * sizeof(double));
    std::memcpy(r_.velocity.data() + 5 * n_, v.data(), 5 * sizeof(double));
    double* loads = r_.bearing_loads.data() + 5 * ns_ * n_;
    for (int k = 0; k < ns_; ++k) std::memcpy(loads + 5 * k, local[k].data(), 5 * sizeof(double));
    ++n_;
  }
  void finish() {
    r_.displacement.conservativeResize(n_, 5);
    r_.velocity.conservativeResize(n_, 5);
    r_.bearing_loads.conservativeResize(n_, 5 * ns_);
  }
  long size() const { return n_; }

 private:
  void grow() {
    cap_ *= 2;
    r_.displacement.conservativeResize(cap_, 5);
    r_.velocity.conservativeResize(cap_, 5);
    r_.bearing_loads.conservativeResize(cap_, 5 * ns_);
  }
  SimulationResult& r_;
  int ns_;
  long cap_;
  long n_ = 0;
};

}  // namespace screwdyn::detail
