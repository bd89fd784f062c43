// C++ unit tests of the rotor system and its integrators (each names its oracle).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "screwdyn/errors.hpp"
#include "screwdyn/linear_support.hpp"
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
