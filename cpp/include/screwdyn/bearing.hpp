// Nonlinear Hertzian rolling-element bearings, paper eqs (20)-(39).
//
// The outer race is fixed in the housing, the inner race follows the rotor with the 5-DOF
// displacement d = [x, y, z, theta, phi] at the bearing.  Every load returned is the load the
// bearing applies to the rotor, [fx, fy, fz, mx, my].  Element j sits at
// psi_j = cage_angle + 2 pi j / Z (eq 35), measured from the x axis.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "screwdyn/types.hpp"

namespace screwdyn {

// cos and sin of every element angle for one cage angle; computed once per time step and
// reused across the nonlinear iterations of that step.
struct ElementTrig {
  std::vector<double> c, s;
};

class Bearing {
 public:
  virtual ~Bearing() = default;

  int n_elements() const { return n_; }
  double pitch_diameter() const { return dm_; }
  double element_diameter() const { return D_; }
  double radial_clearance() const { return rc_; }
  virtual double exponent() const = 0;
  virtual double deflection_constant() const = 0;
  // Unloaded contact angle used in the cage speed, eq (36) (0 for a roller bearing).
  virtual double nominal_contact_angle() const = 0;
  // Axial load capacity of the model: a cylindrical roller bearing carries none.
  virtual bool carries_axial() const = 0;
  virtual std::string describe() const = 0;

  // Eq (36): cage speed for a fixed outer race, omega_c = Omega/2 (1 - D cos(alpha)/d_m).
  double cage_speed(double shaft_speed) const;

  // Fill trig with cos/sin of psi_j = cage_angle + 2 pi j / Z.
  void element_trig(double cage_angle, ElementTrig& trig) const;
  // The same from cos and sin of the cage angle.
  void element_trig(double cos_cage, double sin_cage, ElementTrig& trig) const;
  // cos and sin of 2 pi j / Z: the element angles in the frame that turns with the cage.
  const std::vector<double>& base_cos() const { return base_c_; }
  const std::vector<double>& base_sin() const { return base_s_; }

  // The kernel: loads on the rotor and, when K is non-null, the stiffness -d load/d disp.
  virtual void evaluate(const Vec5& disp, const ElementTrig& trig, Vec5& load,
                        Mat5* stiffness) const = 0;
  // Normal load Q_j of every element (summed over contact sets).
  virtual Eigen::VectorXd element_loads(const Vec5& disp, double cage_angle) const = 0;
  // Largest normal deflection of any contact, m (for divergence checks).
  virtual double max_deflection(const Vec5& disp, const ElementTrig& trig) const = 0;
  // Elastic energy stored in the contacts, sum K delta^(n+1)/(n+1), J.
  virtual double potential_energy(const Vec5& disp, const ElementTrig& trig) const = 0;
  // A cheap upper bound of max_deflection (no loop over elements).
  virtual double deflection_bound(const Vec5& disp) const;
  // Bearing::deflection_bound with |a| + |b| for its Euclidean norms: never below it, no
  // square root, not virtual (the integrators' per-step divergence guard, for the bearings
  // that keep Bearing::deflection_bound).
  double deflection_bound_l1(const Vec5& d) const {
    return std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]) +
           0.5 * dm_ * (std::abs(d[3]) + std::abs(d[4]));
  }

  Vec5 loads(const Vec5& disp, double cage_angle) const;
  Mat5 stiffness(const Vec5& disp, double cage_angle) const;

  // Inner-race displacement under which the bearing balances an external load applied to
  // the inner race: loads(d) + applied = 0 (damped Newton on the analytic stiffness).
  Vec5 static_displacement(const Vec5& applied, double cage_angle = 0.0) const;

 protected:
  Bearing(int n_elements, double element_diameter, double pitch_diameter,
          double radial_clearance);
  // Positive sizes, pitch circle larger than the element, clearance smaller than the element,
  // and the elements fit on the pitch circle; messages name e.g. "roller_diameter".
  void check_element_geometry(const char* element, const char* count) const;
  // Arguments of the public per-call functions: finite, and no larger than the bearing.
  void check_call(const Vec5& disp, double cage_angle) const;
  int n_;
  double D_, dm_, rc_;
  std::vector<double> base_c_, base_s_;
};

class RollerBearing final : public Bearing {
 public:
  RollerBearing(int n_rollers, double roller_diameter, double effective_length,
                double pitch_diameter, double radial_clearance = 0.0);

  double exponent() const override { return 10.0 / 9.0; }
  double deflection_constant() const override { return K_; }
  double nominal_contact_angle() const override { return 0.0; }
  bool carries_axial() const override { return false; }
  double effective_length() const { return l_; }
  std::string describe() const override;

  void evaluate(const Vec5& disp, const ElementTrig& trig, Vec5& load,
                Mat5* stiffness) const override;
  Eigen::VectorXd element_loads(const Vec5& disp, double cage_angle) const override;
  // Q_j of every roller into q (resized to Z x 1), without the argument checks (hot loops).
  void contact_loads(const Vec5& disp, const ElementTrig& trig, Eigen::MatrixXd& q) const;
  double max_deflection(const Vec5& disp, const ElementTrig& trig) const override;
  double potential_energy(const Vec5& disp, const ElementTrig& trig) const override;

 private:
  double l_, K_;
};

class BallBearing final : public Bearing {
 public:
  BallBearing(int n_balls, double ball_diameter, double pitch_diameter,
              double inner_groove_radius, double outer_groove_radius, double contact_angle,
              double radial_clearance = 0.0, bool four_point = true);

  double exponent() const override { return 1.5; }
  double deflection_constant() const override { return K_; }
  double nominal_contact_angle() const override { return alpha0_; }
  bool carries_axial() const override { return true; }
  std::string describe() const override;

  double inner_groove_radius() const { return ri_; }
  double outer_groove_radius() const { return ro_; }
  bool four_point() const { return four_point_; }
  int n_sets() const { return four_point_ ? 2 : 1; }
  // A = r_i + r_o - D, unloaded distance of the groove curvature centres (eq 25).
  double curvature_centre_distance() const { return A_; }
  // r_j of eq (28): radius of the locus of inner groove curvature centres.
  double inner_centre_radius() const { return rj_; }
  double k_inner() const { return Ki_; }
  double k_outer() const { return Ko_; }
  // A sin(alpha0) and A cos(alpha0): the unloaded groove-centre offsets (eqs 25-27).
  double axial_offset() const { return As_; }
  double radial_offset() const { return Ac_; }

  void evaluate(const Vec5& disp, const ElementTrig& trig, Vec5& load,
                Mat5* stiffness) const override;
  Eigen::VectorXd element_loads(const Vec5& disp, double cage_angle) const override;
  double max_deflection(const Vec5& disp, const ElementTrig& trig) const override;
  double potential_energy(const Vec5& disp, const ElementTrig& trig) const override;
  // Loaded contact angle alpha_j of each element and contact set, eq (29): (Z, n_sets).
  Eigen::MatrixXd contact_angles(const Vec5& disp, double cage_angle) const;
  // Normal load of each element and contact set: (Z, n_sets).
  Eigen::MatrixXd set_loads(const Vec5& disp, double cage_angle) const;
  // The same into q (resized to Z x n_sets), without the argument checks (hot loops).
  void contact_loads(const Vec5& disp, const ElementTrig& trig, Eigen::MatrixXd& q) const;

 private:
  // A contact set at +alpha0 (-alpha0) is a raceway arc on one side of the groove: it can only
  // touch while the loaded angle keeps its sign.  A deep-groove bearing (alpha0 = 0) has no
  // such restriction.
  bool contact_side_ok(int set, double u) const {
    return alpha0_ == 0.0 || (set == 0 ? u > 0.0 : u < 0.0);
  }
  // f(j, set, u, v) for every element and contact set, with u = +-A sin(a0) + dz and
  // v = A cos(a0) + dr (eqs 25-27, 29).
  template <class F>
  void for_each_geometry(const Vec5& d, const ElementTrig& t, F&& f) const {
    for (int j = 0; j < n_; ++j) {
      const double dz = d[2] + rj_ * (d[3] * t.s[j] - d[4] * t.c[j]);
      const double dr = d[0] * t.c[j] + d[1] * t.s[j] - rc_;
      for (int set = 0; set < n_sets(); ++set) f(j, set, (set == 0 ? As_ : -As_) + dz, Ac_ + dr);
    }
  }
  // f(j, set, u, v, delta) for every contact that carries load (delta > 0, eq 24).
  template <class F>
  void for_each_contact(const Vec5& d, const ElementTrig& t, F&& f) const {
    for_each_geometry(d, t, [&](int j, int set, double u, double v) {
      if (!contact_side_ok(set, u) || !(v > 0.0)) return;  // as in evaluate()
      const double delta = std::sqrt(u * u + v * v) - A_;
      if (delta > 0.0) f(j, set, u, v, delta);
    });
  }
  double ri_, ro_, alpha0_, A_, rj_, Ki_, Ko_, K_;
  bool four_point_;
  double As_, Ac_;  // A sin(alpha0), A cos(alpha0)
};

using BearingPtr = std::shared_ptr<const Bearing>;

}  // namespace screwdyn
