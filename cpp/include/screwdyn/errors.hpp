// Exceptions thrown by the screwdyn engine.
//
// InvalidArgument derives from std::invalid_argument so that pybind11 turns it into
// ValueError with the same message.  SolverError carries the time, the state and the
// reason of a failed integration; the Python layer re-raises it as screwdyn.SolverError.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace screwdyn {

class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& reason, double time, std::vector<double> state)
      : std::runtime_error(format(reason, time)), reason_(reason), time_(time),
        state_(std::move(state)) {}
  const std::string& reason() const { return reason_; }
  double time() const { return time_; }
  const std::vector<double>& state() const { return state_; }

 private:
  static std::string format(const std::string& reason, double time) {
    std::ostringstream os;
    os.precision(9);
    os << "solver failed at t = " << time << " s: " << reason;
    return os.str();
  }
  std::string reason_;
  double time_;
  std::vector<double> state_;
};

namespace detail {

inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace detail

// Argument checks used by every constructor: the message names the argument and value.
inline void require_finite(const char* name, double v) {
  if (!std::isfinite(v))
    throw InvalidArgument(std::string(name) + " must be finite, got " + detail::fmt(v));
}
inline void require_positive(const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InvalidArgument(std::string(name) + " must be positive and finite, got " +
                          detail::fmt(v));
}
inline void require_non_negative(const char* name, double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw InvalidArgument(std::string(name) + " must be non-negative and finite, got " +
                          detail::fmt(v));
}
template <class Vec>
inline void require_finite_vector(const char* name, const Vec& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InvalidArgument(std::string(name) + "[" + std::to_string(i) +
                            "] must be finite, got " + detail::fmt(v[i]));
}

}  // namespace screwdyn
