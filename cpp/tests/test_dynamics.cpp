// C++ unit tests of the rotor system and its integrators (each names its oracle).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include "screwdyn/errors.hpp"
#include "screwdyn/linear_support.hpp"
#include "screwdyn/cases.hpp"
#include "rotor_system_detail.hpp"  // cpp/src: the divergence guard
#include "screwdyn/mounting.hpp"
#include "screwdyn/rotor_system.hpp"

using namespace screwdyn;

namespace {
RotorSystem linear(double k, double speed = 0.0) {
  Vec5 kd;
  kd << k, k, k, 1e4, 1e4;
  auto s = std::make_shared<LinearSupport>(Mat5(kd.asDiagonal()));
  return RotorSystem(Rotor(2.0, 4e-3, 0.0), speed, {Support{s, 0.0}}, 0.0);
}
}  // namespace

TEST_CASE("natural frequency of a linear single-DOF oscillator") {
  // Oracle: closed form f = sqrt(k/m) / (2 pi).
  const RotorSystem s = linear(1e7);
  const Eigen::VectorXd f = s.natural_frequencies_at(Vec5::Zero(), 0.0);
  CHECK(f.size() == 5);
  CHECK(f[f.size() - 1] == doctest::Approx(std::sqrt(1e7 / 2.0) / (2 * kPi)).epsilon(1e-10));
}

TEST_CASE("all integrators follow x0 cos(w t)") {
  // Oracle: closed form free vibration; average acceleration's phase error w^3 dt^2 t / 12.
  const RotorSystem s = linear(1e7);
  ConstantLoad zero(Vec5::Zero());
  for (Method m : {Method::AverageAcceleration, Method::AverageAccelerationNewton,
                   Method::CvodeBdf, Method::CvodeAdams}) {
    SimulationOptions o;
    o.method = m;
    o.t_end = 2e-3;
    o.dt = 1e-7;
    o.tol = 1e-12;
    o.rtol = 1e-11;
    o.atol = 1e-16;
    o.q0[0] = 1e-6;
    const SimulationResult r = s.simulate(zero, o);
    REQUIRE(r.ok);
    const double w = std::sqrt(1e7 / 2.0);
    double err = 0.0;
    for (std::size_t i = 0; i < r.time.size(); ++i)
      err = std::max(err, std::abs(r.displacement(static_cast<Eigen::Index>(i), 0) -
                                   1e-6 * std::cos(w * r.time[i])));
    CHECK(err < 1e-6 * 1e-4);
  }
}

TEST_CASE("divergence is reported, not NaN") {
  // Oracle: behaviour -- an unbounded growth of the state must stop the run.
  Vec5 kd = Vec5::Constant(1e7);
  auto lin = std::make_shared<LinearSupport>(Mat5(kd.asDiagonal()));
  RotorSystem s(Rotor(2.0, 4e-3, 0.0), 0.0, {Support{lin, 0.0}}, 0.0);
  Vec5 huge = Vec5::Zero();
  huge[0] = 1e300;
  ConstantLoad load(huge);
  SimulationOptions o;
  o.t_end = 1e-3;
  o.dt = 1e-6;
  const SimulationResult r = s.simulate(load, o);
  CHECK_FALSE(r.ok);
  CHECK(!r.failure.empty());
  CHECK(r.time.size() >= 1);
}

TEST_CASE("bad options throw") {
  const RotorSystem s = linear(1e7);
  ConstantLoad zero(Vec5::Zero());
  SimulationOptions o;
  o.t_end = 1e-3;
  o.dt = -1.0;
  CHECK_THROWS_AS(s.simulate(zero, o), InvalidArgument);
  CHECK_THROWS_AS(parse_method("euler"), InvalidArgument);
}

namespace {
// A load that fails midway through a run, as a user callback might.
class FailingLoad final : public Load {
 public:
  Vec5 at(double t) const override {
    if (t > 2e-4) throw std::runtime_error("load table lookup failed");
    return Vec5::Zero();
  }
  Vec5 mean() const override { return Vec5::Zero(); }
};
}  // namespace

TEST_CASE("an exception thrown midway through CVODE propagates and leaks nothing") {
  // Oracle: RAII -- CvodeRun's destructor frees the SUNDIALS objects on the way out; the
  // sanitizer and valgrind jobs of .ci/run check that no byte leaks here.
  const RotorSystem s = linear(1e7);
  FailingLoad load;
  for (Method m : {Method::CvodeBdf, Method::CvodeAdams, Method::AverageAcceleration}) {
    SimulationOptions o;
    o.method = m;
    o.t_end = 1e-3;
    o.dt = 1e-6;
    o.q0[0] = 1e-6;
    CHECK_THROWS_WITH_AS(s.simulate(load, o), "load table lookup failed", std::runtime_error);
  }
}

// ------------------------------------------------------------ CVODE kernels

#include <sunmatrix/sunmatrix_dense.h>

#include "sundials_kernels.hpp"

namespace {
struct Sun {
  SUNContext ctx = nullptr;
  Sun() { SUNContext_Create(nullptr, &ctx); }
  ~Sun() { SUNContext_Free(&ctx); }
};

}  // namespace

TEST_CASE("the block Schur solver solves (I - gamma J) x = r like a dense LU") {
  // Oracle: Eigen's full-pivoting LU of the assembled 10x10 matrix I - gamma J with
  // J = [[0, I], [A, B]] (A, B random), through the same SUNDIALS calls CVODE makes
  // (SUNMatCopy, SUNMatScaleAddI, SUNLinSolSetup, SUNLinSolSolve).
  Sun s;
  SUNMatrix J = detail::sun::new_block_matrix(s.ctx);
  SUNMatrix M = SUNMatClone(J);
  SUNLinearSolver ls = detail::sun::new_block_solver(s.ctx);
  N_Vector x = detail::sun::new_vector(s.ctx), b = N_VClone(x);
  REQUIRE((J && M && ls && x && b));
  CHECK(SUNLinSolGetType(ls) == SUNLINEARSOLVER_DIRECT);
  std::srand(7);
  for (double gamma : {1e-9, 1e-7, 1e-5, 3e-4}) {
    auto& jb = detail::sun::block(J);
    jb.a = 0.0;
    jb.b = 1.0;
    jb.P = Mat5::Random() * 1e11;  // -M^-1 K scale of the paper case
    jb.Q = Mat5::Random() * 1e2;
    REQUIRE(SUNMatCopy(J, M) == 0);
    REQUIRE(SUNMatScaleAddI(-gamma, M) == 0);
    REQUIRE(SUNLinSolInitialize(ls) == 0);
    REQUIRE(SUNLinSolSetup(ls, M) == 0);
    Vec10 r = Vec10::Random();
    std::copy(r.data(), r.data() + 10, N_VGetArrayPointer(b));
    REQUIRE(SUNLinSolSolve(ls, M, x, b, 0.0) == 0);
    Mat10 dense = Mat10::Zero();
    dense.topRightCorner<5, 5>().setIdentity();
    dense.bottomLeftCorner<5, 5>() = jb.P;
    dense.bottomRightCorner<5, 5>() = jb.Q;
    dense = Mat10::Identity() - gamma * dense;
    const Vec10 want = dense.fullPivLu().solve(r);
    const Vec10 got = Eigen::Map<const Vec10>(N_VGetArrayPointer(x));
    CHECK((got - want).norm() <= 1e-12 * want.norm());
    // the matrix-vector product of the block matrix is the dense one
    N_Vector y = N_VClone(x);
    REQUIRE(SUNMatMatvec(M, x, y) == 0);
    CHECK((Eigen::Map<const Vec10>(N_VGetArrayPointer(y)) - dense * got).norm() <=
          1e-12 * r.norm() * dense.norm());
    N_VDestroy(y);
  }
  // a singular Schur complement is a recoverable setup failure, not a crash
  auto& mb = detail::sun::block(M);
  mb.a = 1.0;
  mb.b = 0.0;
  mb.P.setZero();
  mb.Q.setZero();
  CHECK(SUNLinSolSetup(ls, M) > 0);
  N_VDestroy(b);
  N_VDestroy(x);
  SUNLinSolFree(ls);
  SUNMatDestroy(M);
  SUNMatDestroy(J);
}

TEST_CASE("the 10-state vector's operations") {
  // Oracle: hand arithmetic on small integers (exact in floating point).
  Sun s;
  N_Vector x = detail::sun::new_vector(s.ctx), y = N_VClone(x), z = N_VClone(x),
           w = N_VClone(x);
  REQUIRE(N_VGetLength(x) == 10);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  REQUIRE(N_VGetLocalLength(x) == 10);  // deprecated in SUNDIALS 6, still called by some modules
#pragma GCC diagnostic pop
  CHECK(N_VGetVectorID(x) == SUNDIALS_NVEC_CUSTOM);
  double* xd = N_VGetArrayPointer(x);
  double* yd = N_VGetArrayPointer(y);
  for (int i = 0; i < 10; ++i) {
    xd[i] = i - 4.0;
    yd[i] = 2.0;
  }
  N_VLinearSum(2.0, x, -1.0, y, z);
  CHECK(N_VGetArrayPointer(z)[9] == 8.0);
  N_VConst(0.5, w);
  CHECK(N_VWrmsNorm(y, w) == 1.0);
  CHECK(N_VMaxNorm(x) == 5.0);
  CHECK(N_VMin(x) == -4.0);
  CHECK(N_VDotProd(x, y) == 10.0);
  CHECK(N_VL1Norm(x) == 25.0);
  realtype c[3] = {1.0, 2.0, -1.0};
  N_Vector X[3] = {x, y, z};
  REQUIRE(N_VLinearCombination(3, c, X, w) == 0);  // x + 2 y - (2 x - y) = 3 y - x
  for (int i = 0; i < 10; ++i) CHECK(N_VGetArrayPointer(w)[i] == 6.0 - (i - 4.0));
  N_VInv(y, z);
  CHECK(N_VGetArrayPointer(z)[3] == 0.5);
  CHECK(N_VInvTest(x, z) == SUNFALSE);  // x[4] == 0
  for (N_Vector v : {x, y, z, w}) N_VDestroy(v);
}

TEST_CASE("CVODE on the engine's kernels is as accurate as on SUNDIALS' serial vector and LU") {
  // Oracle: the same integration on SUNDIALS' own N_Vector_Serial and SUNLinSol_Dense
  // (options.sundials_dense), and a tight reference run (rtol 1e-12).  The kernels change only
  // rounding, which changes the step sequence, so the two runs differ by about their error
  // against the reference (relative 1e-6 over 2 ms at rtol 1e-8) and not by more.
  const RotorSystem s = paper1997_system();
  PulseLoad pulse(paper1997_impulse_force(), paper1997_impulse_duration());
  SimulationOptions tight;
  tight.method = Method::CvodeBdf;
  tight.t_end = 2e-3;
  tight.dt = 1e-6;
  tight.rtol = 1e-12;
  tight.atol = 1e-16;
  const SimulationResult ref = s.simulate(pulse, tight);
  REQUIRE(ref.ok);
  const double scale = ref.displacement.leftCols<3>().cwiseAbs().maxCoeff();
  auto error = [&](const SimulationResult& r) {
    return (r.displacement - ref.displacement).leftCols<3>().cwiseAbs().maxCoeff() / scale;
  };
  for (Method m : {Method::CvodeBdf, Method::CvodeAdams}) {
    for (NonlinearSolver n : {NonlinearSolver::Newton, NonlinearSolver::FixedPoint}) {
      SimulationOptions o = tight;
      o.method = m;
      o.nonlinear_solver = n;
      o.rtol = 1e-8;
      o.atol = 1e-14;
      const SimulationResult a = s.simulate(pulse, o);
      o.sundials_dense = true;
      const SimulationResult b = s.simulate(pulse, o);
      REQUIRE((a.ok && b.ok));
      REQUIRE(a.displacement.rows() == ref.displacement.rows());
      REQUIRE(b.displacement.rows() == ref.displacement.rows());
      CAPTURE(method_name(m));
      CAPTURE(static_cast<int>(n));
      const double ea = error(a), eb = error(b);
      CAPTURE(ea);
      CAPTURE(eb);
      CHECK(eb < 1e-5);
      CHECK(ea <= 3.0 * eb);
      if (n == NonlinearSolver::FixedPoint) CHECK(a.stats.jacobian_evals == 0);
      if (n == NonlinearSolver::Newton) CHECK(a.stats.jacobian_evals > 0);
    }
  }
}

TEST_CASE("the divergence guard clears only states check_divergence passes") {
  // Oracle: RotorSystem::check_divergence itself (the guard is a sufficient test of it; when
  // the guard clears a state, the full check must pass).  Two systems: the paper's (roller
  // and ball bearings, no virtual call in the guard) and one on a linear support and a
  // mirrored ball bearing (virtual deflection bounds).  States from 1e-9 to 1e-2 (log-uniform
  // magnitudes, random signs), some NaN and inf.
  const RotorSystem paper = paper1997_system();
  Vec5 kd;
  kd << 1e7, 1e7, 1e7, 1e4, 1e4;
  const RotorSystem mixed(
      Rotor(2.0, 4e-3, 1e-3), 1000.0,
      {Support{std::make_shared<LinearSupport>(Mat5(kd.asDiagonal())), -0.05},
       Support{std::make_shared<FacingBearing>(paper.supports()[2].bearing, -1), 0.06}},
      0.0);
  SimulationOptions o;
  o.t_end = 1e-3;
  std::uint64_t state = 99;
  auto uniform = [&state]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  for (const RotorSystem* s : {&paper, &mixed}) {
    const detail::DivergenceGuard guard(*s, o);
    int cleared = 0, refused = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      Vec5 q, v;
      for (int i = 0; i < 5; ++i) {
        q[i] = (uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -9.0 + 7.0 * uniform());
        v[i] = (uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -3.0 + 4.0 * uniform());
      }
      if (trial % 97 == 0) q[trial % 5] = std::numeric_limits<double>::quiet_NaN();
      if (trial % 89 == 0) v[trial % 5] = std::numeric_limits<double>::infinity();
      bool threw = false;
      try {
        s->check_divergence(1e-4, q, v, o);
      } catch (const SolverError&) {
        threw = true;
      }
      if (guard.clear(q, v)) {
        ++cleared;
        CHECK_FALSE(threw);
      }
      if (threw) ++refused;
    }
    CHECK(cleared > 400);  // neither side vacuous
    CHECK(refused > 400);
  }
}
