#include "screwdyn/linear_support.hpp"

#include <sstream>

#include "screwdyn/errors.hpp"

namespace screwdyn {

namespace {
Mat5 checked(const Mat5& k) {
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      if (!std::isfinite(k(i, j)))
        throw InvalidArgument("stiffness[" + std::to_string(i) + ", " + std::to_string(j) +
                              "] must be finite, got " + detail::fmt(k(i, j)));
      if (std::abs(k(i, j) - k(j, i)) > 1e-12 * (std::abs(k(i, j)) + std::abs(k(j, i))))
        throw InvalidArgument("stiffness must be symmetric: stiffness[" + std::to_string(i) +
                              ", " + std::to_string(j) + "] = " + detail::fmt(k(i, j)) +
                              " but stiffness[" + std::to_string(j) + ", " + std::to_string(i) +
                              "] = " + detail::fmt(k(j, i)));
    }
  Eigen::SelfAdjointEigenSolver<Mat5> es(k);
  if (es.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff()))
    throw InvalidArgument("stiffness must be positive semi-definite, its smallest eigenvalue is " +
                          detail::fmt(es.eigenvalues().minCoeff()));
  return k;
}
}  // namespace

// Bearing's element bookkeeping is not used by a linear support: 3 dummy "elements".
LinearSupport::LinearSupport(const Mat5& k) : Bearing(3, 1.0, 2.0, 0.0), K_(checked(k)) {}

std::string LinearSupport::describe() const {
  std::ostringstream os;
  os << "LinearSupport(diag(stiffness)=[" << K_(0, 0) << ", " << K_(1, 1) << ", " << K_(2, 2)
     << ", " << K_(3, 3) << ", " << K_(4, 4) << "])";
  return os.str();
}

void LinearSupport::evaluate(const Vec5& d, const ElementTrig&, Vec5& load,
                             Mat5* stiffness) const {
  load.noalias() = -K_ * d;
  if (stiffness) *stiffness = K_;
}

double LinearSupport::potential_energy(const Vec5& d, const ElementTrig&) const {
  return 0.5 * d.dot(K_ * d);
}

Eigen::VectorXd LinearSupport::element_loads(const Vec5&, double) const {
  return Eigen::VectorXd::Zero(0);
}

}  // namespace screwdyn
