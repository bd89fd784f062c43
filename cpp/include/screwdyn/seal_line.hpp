// The interlobe seal line.
//
// For every table point of the male (and of the female) profile: the male rotation angle rho
// (rad) at which that point is on the contact line between the rotors (NaN where it never
// is, e.g. a blow-hole or tip region: its helical line then runs from end plane to end plane).
// Lobe copies follow by symmetry: the copy of a point one male pitch ahead touches 2*pi/N_m
// of male rotation earlier (male) or later (female, one female pitch).  In 3-D the contact
// points lie at z = (L/tau_m)(rho + m*2*pi/N_m - theta_m) for the male angle theta_m (integer
// m with z in [-L, 0]): the male helix turns the section at z by theta_m + (tau_m/L) z.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "screwdyn/profile.hpp"
#include "screwdyn/rotor_pair.hpp"

namespace screwdyn {

class SealLine {
 public:
  // Tabulated seal angles, one per table point (NaN: never in contact).
  SealLine(Profile male, Profile female, MeshGeometry g, std::vector<double> male_angle,
           std::vector<double> female_angle);
  // The same with the conjugate gaps of a seal line found by from_meshing (a copy restored
  // from its parts, e.g. by pickle): sizes of the tables, each gap NaN or >= 0.
  SealLine(Profile male, Profile female, MeshGeometry g, std::vector<double> male_angle,
           std::vector<double> female_angle, std::vector<double> male_gap,
           std::vector<double> female_gap);
  // From the meshing condition (the common normal through the pitch point), each candidate
  // accepted when the conjugate point lies within `tolerance` (m) of the other profile.
  static SealLine from_meshing(Profile male, Profile female, MeshGeometry g,
                               double tolerance = -1.0);

  const Profile& male() const { return male_; }
  const Profile& female() const { return female_; }
  const MeshGeometry& geometry() const { return g_; }
  const std::vector<double>& male_angle() const { return male_angle_; }
  const std::vector<double>& female_angle() const { return female_angle_; }
  // Distance (m) of the conjugate point to the other profile at contact (NaN: no contact or
  // tabulated data).
  const std::vector<double>& male_gap() const { return male_gap_; }
  const std::vector<double>& female_gap() const { return female_gap_; }

  // Contact points at male angle theta_m for a rotor of length L and male wrap tau, in the
  // male frame (origin at the male suction-plane centre): (k, 3) rows [x, y, z]; from the male
  // table points (side 0) or the female ones (side 1).
  Eigen::Matrix<double, Eigen::Dynamic, 3> curve(double theta_m, double length, double wrap,
                                                 int side = 0) const;

 private:
  Profile male_, female_;
  MeshGeometry g_;
  std::vector<double> male_angle_, female_angle_, male_gap_, female_gap_;
};

}  // namespace screwdyn
