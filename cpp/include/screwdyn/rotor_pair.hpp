// Meshing geometry of a male/female rotor pair and the generated symmetric circular profile.
//
// Transverse-plane frames: male centre at the origin, female centre at (A, 0).  At male
// rotation rho (positive about +z) a male point of rotor-frame angle theta sits at the fixed
// angle theta + rho; the female turns at beta = -(N_m/N_f) rho, a female point of rotor-frame
// angle theta_f sitting at theta_f + beta about the female centre.  Pitch radii
// r_m = A N_m/(N_m+N_f), r_f = A N_f/(N_m+N_f); the pitch point is (r_m, 0).
// Tables are given in the meshing position of male rotation 0.
#pragma once

#include <limits>
#include <vector>

#include "screwdyn/profile.hpp"

namespace screwdyn {

struct MeshGeometry {
  int male_lobes, female_lobes;
  double center_distance;
  double male_pitch_radius() const;
  double female_pitch_radius() const;
  double ratio() const { return static_cast<double>(male_lobes) / female_lobes; }  // beta/rho
};

// Signed distance (m) of the point (x, y), given in the profile's own frame, to the polygon of
// the tabulated profile: negative inside the rotor body.  Exact when |distance| <= cap;
// otherwise some value whose magnitude exceeds cap.
double signed_distance(const Profile& p, double x, double y,
                       double cap = std::numeric_limits<double>::infinity());

// First distance s in [s0, s1] along the ray o + s*u at which the point enters the body of
// profile p whose centre is c and which is turned by `rotation`; s1 when it does not.  The
// search marches `steps` steps and then bisects to 1e-12 of the interval.
double ray_entry(const Profile& p, double cx, double cy, double rotation, double ox, double oy,
                 double ux, double uy, double s0, double s1, int steps = 96);

// Largest interpenetration depth (m) of the two bodies over one meshing period (n_rot male
// rotations), checking every table point of each rotor against the other: <= 0 means no
// interference.
double max_interference(const Profile& male, const Profile& female, const MeshGeometry& g,
                        int n_rot = 720);

struct GeneratedPair {
  Profile male, female;
  double lobe_radius;
  // Male rotation at which each female table point is touched by the male, found by the
  // sweep that generates the female (the minimiser over rho of the distance to the male body
  // along the point's ray): an independent second route to the meshing-condition seal angles.
  std::vector<double> female_sweep_angle;
  // That minimum distance minus the table radius: 0 where the male touches the point, > 0
  // where the female is capped by its pitch circle and never touched.
  std::vector<double> female_sweep_gap;
};

// Symmetric circular profile (Lysholm type, see docs/geometry.md): the male lobe is a circular
// arc of radius r0 centred on the male pitch circle, the male root is the pitch circle; the
// female is the conjugate envelope of the male body over the meshing (in polar form, capped by
// the female pitch circle): a circular groove with flanks cut by the male lobe corners.
// lobe_radius <= 0 picks 0.3 of the pitch arc 2*pi*A/(N_m+N_f).  lobe_aspect != 1 replaces
// the lobe circle by an ellipse with semi-axes r0 (radial) and lobe_aspect*r0 (tangential):
// the "elliptic-arc" variant, whose lobe is touched progressively instead of all at once.
GeneratedPair generate_symmetric_circular(int male_lobes, int female_lobes,
                                          double center_distance, double lobe_radius,
                                          int points_per_lobe, double lobe_aspect = 1.0);

}  // namespace screwdyn
