// The bearing kernels of the speed case of issue 16, one at a time (docs/performance.md,
// "Profile of one step").  Runs the speed case once (paper rotor, constant Table 3 load,
// average acceleration, dt = 1 us, tol 1e-3, 0.05 s), keeps each step's displacement in the
// cage frame of each support, then times, over those 50,001 displacements: each kernel alone
// (kernels::roller / kernels::ball, inlined into an x86-64-v3 function as in the engine's
// clone), the whole generalised force (detail::generalised_force, with the cage-angle
// update), the loads + stiffness pair (the Newton / CVODE path), and the whole run.  Prints
// the best of N repetitions (argv[1], default 9) of thread CPU time.
//   ./build/dev/screwdyn_bench_kernels 9
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bearing_kernels.hpp"
#include "rotor_system_detail.hpp"
#include "screwdyn/rotor_system.hpp"
#include "speed_case.hpp"

using namespace screwdyn;

namespace {

using bench::thread_cpu_seconds;

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define V3 __attribute__((target("arch=x86-64-v3")))
#else
#define V3
#endif

// d: per step, 3 supports x 5 cage-frame displacements
V3 double time_roller(const kernels::RollerData& kd, const std::vector<double>& d, int k,
                      long n) {
  double sink = 0;
  for (long i = 0; i < n; ++i) {
    double fl[2], kl[3];
    const double* x = &d[15 * i + 5 * k];
    kernels::roller<false>(kd, x[0], x[1], fl, kl);
    sink += fl[0] + fl[1];  // every output (else the compiler drops the work of the others)
  }
  return sink;
}

V3 double time_ball(const kernels::BallData& kd, const std::vector<double>& d, int k, long n) {
  double sink = 0;
  for (long i = 0; i < n; ++i) {
    double fl[5];
    kernels::ball<false>(kd, &d[15 * i + 5 * k], fl, nullptr);
    sink += fl[0] + fl[1] + fl[2] + fl[3] + fl[4];
  }
  return sink;
}

V3 double time_stiffness(const kernels::RollerData& kr, const kernels::BallData& kb,
                         const std::vector<double>& d, int kroller, int kball, long n) {
  double sink = 0;
  for (long i = 0; i < n; ++i) {
    double fl[5], kl[25] = {};
    const double* x = &d[15 * i + 5 * kroller];
    kernels::roller<true>(kr, x[0], x[1], fl, kl);
    sink += fl[0] + fl[1] + kl[0] + kl[1] + kl[2];
    kernels::ball<true>(kb, &d[15 * i + 5 * kball], fl, kl);
    for (int j = 0; j < 5; ++j) sink += fl[j];
    for (int j = 0; j < 25; ++j) sink += kl[j];
  }
  return sink;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  const RotorSystem s = paper1997_system();
  const ConstantLoad load = bench::speed_case_load();
  const SimulationOptions o = bench::speed_case_options();
  const SimulationResult r = s.simulate(load, o);
  const long n = r.displacement.rows();
  const int ns = s.n_supports();
  if (ns != 3) return std::fprintf(stderr, "expected the paper's three supports\n"), 1;
  detail::Workspace w;
  w.init(s, false);
  std::vector<double> d;
  for (long i = 0; i < n; ++i) {
    w.step_to(s, i, o.dt);
    const Vec5 q = r.displacement.row(i).transpose();
    for (int k = 0; k < ns; ++k) {
      const Vec5 st = detail::station(s.supports()[k].position, q);
      const double c = w.cos_cage[k], sn = w.sin_cage[k];
      const double x[5] = {c * st[0] + sn * st[1], -sn * st[0] + c * st[1], st[2],
                           c * st[3] + sn * st[4], -sn * st[3] + c * st[4]};
      d.insert(d.end(), x, x + 5);
    }
  }
  int kroller = -1, kball = -1;
  for (int k = 0; k < ns; ++k) (w.kind[k] == detail::Workspace::kRoller ? kroller : kball) = k;
  std::vector<double> best(ns + 4, 1e300);
  double sink = 0;
  for (int rep = 0; rep < reps; ++rep) {
    for (int k = 0; k < ns; ++k) {
      const auto& p = w.params[k];
      const double t0 = thread_cpu_seconds();
      if (w.kind[k] == detail::Workspace::kRoller)
        sink += time_roller(p.roller, d, k, n);
      else
        sink += time_ball(p.ball, d, k, n);
      best[k] = std::min(best[k], thread_cpu_seconds() - t0);
    }
    {
      detail::Workspace w2;
      w2.init(s, false);
      const double t0 = thread_cpu_seconds();
      for (long i = 0; i < n; ++i) {
        w2.step_to(s, i, o.dt);
        sink += detail::generalised_force(s, w2, r.displacement.row(i).transpose(), nullptr)[0];
      }
      best[ns] = std::min(best[ns], thread_cpu_seconds() - t0);
    }
    {
      detail::Workspace w2;
      w2.init(s, false);
      Mat5 K;
      const double t0 = thread_cpu_seconds();
      for (long i = 0; i < n; ++i) {
        w2.step_to(s, i, o.dt);
        sink += detail::generalised_force(s, w2, r.displacement.row(i).transpose(), &K)[0] + K(0, 0);
      }
      best[ns + 3] = std::min(best[ns + 3], thread_cpu_seconds() - t0);
    }
    {
      const auto& pr = w.params[kroller];
      const auto& pb = w.params[kball];
      const double t0 = thread_cpu_seconds();
      sink += time_stiffness(pr.roller, pb.ball, d, kroller, kball, n);
      best[ns + 1] = std::min(best[ns + 1], thread_cpu_seconds() - t0);
    }
    {
      const double t0 = thread_cpu_seconds();
      const SimulationResult rr = s.simulate(load, o);
      best[ns + 2] = std::min(best[ns + 2], thread_cpu_seconds() - t0);
      sink += rr.displacement(0, 0);
    }
  }
  const char* name[2] = {"roller (NU205, 12 rollers)", "ball (QJ205, 13 balls x 2 sets)"};
  std::printf("best of %d, thread CPU time per call over %ld displacements:\n", reps, n);
  for (int k = 0; k < ns; ++k)
    std::printf("  support %d %-32s %7.1f ns\n", k,
                name[w.kind[k] == detail::Workspace::kRoller ? 0 : 1], best[k] / n * 1e9);
  std::printf("  generalised force (3 supports + cage update) %7.1f ns per evaluation\n",
              best[ns] / n * 1e9);
  std::printf("  generalised force with stiffness (Newton, CVODE's Jacobian) %7.1f ns\n",
              best[ns + 3] / n * 1e9);
  std::printf("  loads + stiffness, one roller + the ball      %7.1f ns\n",
              best[ns + 1] / n * 1e9);
  std::printf("  whole run %.2f ms = %.1f ns per step (%ld evaluations)  [%g]\n",
              best[ns + 2] * 1e3, best[ns + 2] / (n - 1) * 1e9, r.stats.rhs_evals, sink);
  return 0;
}
