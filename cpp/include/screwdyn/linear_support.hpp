// A linear elastic support: loads = -K d for a constant symmetric 5x5 stiffness K.
//
// Not part of the paper's model, but the closed-form oracle of the integrators (exact energy
// conservation of average acceleration, single-DOF natural frequencies) and a handy idealised
// support for users.
#pragma once

#include <string>

#include "screwdyn/bearing.hpp"

namespace screwdyn {

class LinearSupport final : public Bearing {
 public:
  explicit LinearSupport(const Mat5& stiffness);
  double exponent() const override { return 1.0; }
  double deflection_constant() const override { return K_.diagonal().maxCoeff(); }
  double nominal_contact_angle() const override { return 0.0; }
  bool carries_axial() const override { return K_(2, 2) > 0.0; }
  std::string describe() const override;
  const Mat5& matrix() const { return K_; }

  void evaluate(const Vec5& disp, const ElementTrig& trig, Vec5& load,
                Mat5* stiffness) const override;
  double potential_energy(const Vec5& disp, const ElementTrig& trig) const override;
  Eigen::VectorXd element_loads(const Vec5& disp, double cage_angle) const override;
  double max_deflection(const Vec5&, const ElementTrig&) const override { return 0.0; }

 private:
  Mat5 K_;
};

}  // namespace screwdyn
