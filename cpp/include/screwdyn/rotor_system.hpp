// The 5-DOF rigid rotor on nonlinear bearings, paper eqs (40)-(48), and its integrators.
//
// State at the centre of gravity: q = [x, y, z, theta, phi], v = dq/dt.  Equations of motion
//   M q'' + G q' = sum_k T_k^T f_k(T_k q, psi_k(t)) + T_L^T f_ext(t)
// with M = diag(m, m, m, I, I), G the gyroscopic matrix of eqs (43)-(44) (G[3,4] = Iz Omega,
// G[4,3] = -Iz Omega), and T_z the map from the CG to a station at axial position z:
// x_z = x + z phi, y_z = y - z theta (eqs 46-48); a load f at z contributes
// mx = -z fy, my = z fx.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "screwdyn/bearing.hpp"
#include "screwdyn/loads.hpp"
#include "screwdyn/types.hpp"

namespace screwdyn {

struct Rotor {
  double mass;           // kg
  double inertia;        // transverse moment of inertia about x and y at the CG, kg m^2
  double polar_inertia;  // about z, kg m^2
  Rotor(double mass, double inertia, double polar_inertia);
};

struct Support {
  BearingPtr bearing;
  double position;  // axial position of the bearing from the CG, m (suction side positive)
  double cage_angle0 = 0.0;  // psi_0 of element 0 at t = 0, rad
  // Viscous damping at the station (N s/m, N m s/rad), in the station's coordinates: the
  // support adds -damping * (station velocity) to its load on the rotor.
  Mat5 damping = Mat5::Zero();
  // Stiffness-proportional damping (s): adds stiffness_damping * K_k, K_k the bearing's
  // tangent stiffness at the reference state of the run (the static equilibrium under the
  // load's mean and gravity).
  double stiffness_damping = 0.0;
};

// Damping of a run in the CG coordinates, and each support's own part (station coordinates).
struct DampingMatrices {
  Mat5 total = Mat5::Zero();          // C of M q'' + (G + C) q' = ...
  std::vector<Mat5> support;          // C_k, in the station's coordinates
  std::vector<bool> support_active;   // C_k != 0
  bool any = false;
};

enum class Method { AverageAcceleration, AverageAccelerationNewton, CvodeBdf, CvodeAdams };
// CVODE's corrector iteration: Newton on the analytic Jacobian, or fixed-point (functional).
enum class NonlinearSolver { Newton, FixedPoint };
NonlinearSolver parse_nonlinear_solver(const std::string& name);  // "newton", "fixed-point"
// CVODE's linear solver: "structured" (the engine's 10-state vector and Schur-complement
// direct solver, false) or "dense" (SUNDIALS' serial vector and dense LU, true).
bool parse_linear_solver(const std::string& name);
// The convergence test of eq (49) in the average-acceleration methods.  Paper: iterate j is
// compared with iterate j-1 of the same step, so a step takes at least two evaluations (the
// paper's step 8, "return to step (3)" until consecutive iterates agree).  PreviousStep: the
// first iterate may also be compared with the previous step's displacement, so a step can be
// accepted after one evaluation (screwdyn before issue 16).
enum class Eq49Test { Paper, PreviousStep };
Eq49Test parse_eq49_test(const std::string& name);  // "paper", "previous-step"
std::string eq49_test_name(Eq49Test t);
Method parse_method(const std::string& name);
std::string method_name(Method m);

struct SimulationOptions {
  Method method = Method::AverageAcceleration;
  double t_end = 0.0;      // s
  double dt = 1e-6;        // time step (average acceleration) / output interval (CVODE), s
  double rtol = 1e-8;      // CVODE relative tolerance
  double atol = 1e-12;     // CVODE absolute tolerance
  double tol = 1e-3;       // eq (49) epsilon
  double tol_floor = 1e-15;  // absolute floor of eq (49): |dq| <= tol |q| + tol_floor
  Eq49Test eq49 = Eq49Test::Paper;  // which iterates eq (49) compares
  int max_iterations = 50;   // per step, average acceleration
  int record_every = 1;      // keep every k-th step and the last (average acceleration)
  long max_steps = 0;        // 0: unlimited (CVODE: internal steps; AA: time steps)
  int max_order = 0;         // CVODE maximum method order, 0: CVODE's default (5 BDF, 12 Adams)
  NonlinearSolver nonlinear_solver = NonlinearSolver::Newton;  // CVODE corrector iteration
  // CVODE: SUNDIALS' serial vector and dense LU instead of the engine's 10-state kernels
  // (a reference for tests; slower)
  bool sundials_dense = false;
  double wall_time_limit = 0.0;     // s, 0: unlimited
  double max_deflection_ratio = 0.02;  // element deflection / element diameter that means divergence
  // A translation of the rotor at a support or its CG beyond this (m) means it has left its
  // supports (a housing clearance is far smaller); 0: no bound.
  double max_displacement = 1e-3;
  Vec5 q0 = Vec5::Zero();
  Vec5 v0 = Vec5::Zero();
};

struct SimulationStats {
  long steps = 0;
  long rhs_evals = 0;
  long jacobian_evals = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long error_test_failures = 0;
  int max_iterations_in_step = 0;
  double wall_time = 0.0;
};


struct SimulationResult {
  std::vector<double> time;
  RowMatrix displacement;   // (n, 5)
  RowMatrix velocity;       // (n, 5)
  RowMatrix bearing_loads;  // (n, 5 * n_supports): each support's own [fx, fy, fz, mx, my]
  SimulationStats stats;
  bool ok = true;
  bool interrupted = false;
  std::string failure;      // why it failed (empty when ok)
  double failure_time = 0.0;
  Vec10 failure_state = Vec10::Zero();
};

// Called now and then with the completed fraction in [0, 1]; return false to stop the run.
using PollFn = std::function<bool(double)>;

class RotorSystem {
 public:
  RotorSystem(Rotor rotor, double speed, std::vector<Support> supports, double load_position,
              const Eigen::Vector3d& gravity = Eigen::Vector3d::Zero(),
              double rayleigh_mass = 0.0, double rayleigh_stiffness = 0.0);

  const Rotor& rotor() const { return rotor_; }
  double speed() const { return speed_; }
  const std::vector<Support>& supports() const { return supports_; }
  double load_position() const { return load_position_; }
  int n_supports() const { return static_cast<int>(supports_.size()); }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  double rayleigh_mass() const { return rayleigh_mass_; }
  double rayleigh_stiffness() const { return rayleigh_stiffness_; }
  // True when any damping is set (supports or Rayleigh).
  bool damped() const;
  // True when some damping is proportional to the bearing stiffness (needs a reference state).
  bool stiffness_proportional() const;
  // Damping matrices with the stiffness-proportional parts linearised about q_ref.
  DampingMatrices damping(const Vec5& q_ref, double t = 0.0) const;
  // Generalised force of gravity at the CG, m [gx, gy, gz, 0, 0].
  Vec5 gravity_force() const;
  // Generalised external force at the CG of a load at time t (with gravity).
  Vec5 applied_force(const Load& load, double t) const;
  // Its time average (with gravity): the static part.
  Vec5 applied_mean(const Load& load) const;

  // Directions of the generalised force f (at the CG) that no support resists: for each DOF i
  // with f[i] != 0, whether a displacement of the rotor along sign(f[i]) e_i meets a restoring
  // force.  Returns the DOF indices times their sign (+1..+5 / -1..-5), empty when all is held.
  std::vector<int> unsupported_directions(const Vec5& f) const;
  // A message naming the direction and the supports.
  std::string describe_unsupported(int signed_dof) const;
  // "[0] RollerBearing(...) at z = ... m; [1] ..."
  std::string describe_supports() const;
  // The static equilibrium under a generalised force at the CG (gravity not added).
  Vec5 equilibrium_generalised(const Vec5& fext, double t = 0.0) const;

  // Cage angle psi_0 of support k at time t (eq 35).
  double cage_angle(int k, double t) const;

  // Generalised bearing force on the rotor at the CG (sum of T_k^T f_k) and, if K is not
  // null, the generalised stiffness -d/dq of it.  Local loads of each support into local.
  Vec5 bearing_force(double t, const Vec5& q, Mat5* K = nullptr,
                     std::vector<Vec5>* local = nullptr) const;
  // Generalised external force at the CG from a load at the load position.
  Vec5 external_force(const Vec5& f) const;

  Mat5 mass_matrix() const;
  Mat5 gyroscopic_matrix(double speed) const;
  Mat5 gyroscopic_matrix() const { return gyroscopic_matrix(speed_); }
  Mat5 stiffness_matrix(const Vec5& q, double t = 0.0) const;

  // Kinetic + elastic energy (J); cage angles at time t.
  double energy(double t, const Vec5& q, const Vec5& v) const;

  // Static equilibrium under a load at the load position (cage angles at time t).
  Vec5 equilibrium(const Vec5& load, double t = 0.0) const;

  // Damped natural frequencies (Hz, ascending, one per mode) linearised about q at speed
  // Omega: eigenvalues of [[0, I], [-M^-1 K, -M^-1 G]].
  Eigen::VectorXd natural_frequencies_at(const Vec5& q, double speed, double t = 0.0) const;
  // With the damping of the system, linearised about q at speed Omega: (n_modes, 2) rows of
  // (damped frequency Hz, damping ratio), sorted by frequency.  A complex pair
  // lambda = -zeta w_n +- i w_d gives w_d / 2 pi and -Re(lambda)/|lambda|; a pair of real
  // eigenvalues (overdamped) gives frequency 0 and zeta = -(l1 + l2) / (2 sqrt(l1 l2)).
  Eigen::MatrixXd damped_modes_at(const Vec5& q, double speed, double t = 0.0) const;

  SimulationResult simulate(const Load& load, const SimulationOptions& options,
                            const PollFn& poll = PollFn()) const;
  // Throws SolverError when the state at time t is not finite, has drifted beyond
  // o.max_displacement, or deflects a rolling element by more than o.max_deflection_ratio of
  // its diameter (the integrators' per-step test).
  void check_divergence(double t, const Vec5& q, const Vec5& v, const SimulationOptions& o) const;

 private:
  friend class CvodeRun;
  // Before a run: every loaded direction resisted (else SolverError naming it).
  void check_supported(const Load& load, const SimulationOptions& o) const;
  SimulationResult simulate_average_acceleration(const Load& load, const SimulationOptions& o,
                                                 const DampingMatrices& c,
                                                 const PollFn& poll) const;
  SimulationResult simulate_cvode(const Load& load, const SimulationOptions& o,
                                  const DampingMatrices& c, const PollFn& poll) const;

  Rotor rotor_;
  double speed_;
  std::vector<Support> supports_;
  double load_position_;
  std::vector<double> cage_speed_;
  Vec5 minv_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
  double rayleigh_mass_ = 0.0, rayleigh_stiffness_ = 0.0;
};

}  // namespace screwdyn
