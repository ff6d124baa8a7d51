// Linearisation about rest and the linear modes (thesis ch. 5, appendix A).
//
// Two paths give the same linear system M qdd + B qd + S q = 0, S = K + G:
//   * analytic: appendix A for a chain hanging from a fixed pivot, all joints
//     sprung, per-node (tapered) m_i, l_i, k_i, b_i;
//   * engine: central differences of aba() about an equilibrium (any model).
// The state matrix A = [0 I; -M^-1 S  -M^-1 B] (eq. 5.1 / A.20) and its
// eigen-decomposition give each mode's frequency, decay time, damping ratio and
// shape (in the engine's relative joint angles q).
#pragma once
#include <complex>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "core/builders.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/model.hpp"

namespace whip {

// A singular state at the linearisation point, or a failed eigen-decomposition.
class LinearizationError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

// Second-order matrices of one linearisation (same coordinates for all four).
struct ChainMatrices {
  Eigen::MatrixXd M;  // inertia
  Eigen::MatrixXd B;  // damping
  Eigen::MatrixXd K;  // joint springs
  Eigen::MatrixXd G;  // gravity (a restoring stiffness at the hanging rest)
};

// theta = R q (eq. A.18): R is lower-triangular ones.
Eigen::MatrixXd relative_to_absolute(int n);

// Eq. A.17 in absolute angles theta, generalised to per-node parameters
// (1-based i, j; m_k the mass at the end of link k):
//   M'_w(i,j) = l_i l_j sum_{k >= max(i,j)} m_k   (+ diag 2/5 m_i r^2 for spheres)
//   G'_w(i,i) = g l_i sum_{k >= i} m_k
//   K'_w = R^-T diag(k) R^-1: (i,i) = k_i + k_{i+1}, (i,i+1) = (i+1,i) = -k_{i+1}  (k_{N+1} = 0)
//   B'_w likewise with b.
// The uniform case reduces to the printed matrices. Requires a planar whip;
// `gravity` is g > 0 (the pivot hangs along -z).
ChainMatrices absolute_chain_matrices(const WhipSpec& whip, double gravity = standard_gravity);

// The same system in relative angles q by congruence, X = R^T X' R: symmetric,
// with K = diag(k) and B = diag(b) exactly (the springs act on relative
// angles). A.19 as printed is M'R, G'R, ...: non-symmetric, same state matrix.
ChainMatrices relative_chain_matrices(const WhipSpec& whip, double gravity = standard_gravity);

// The linear system M qdd + B qd + S q = 0 about an equilibrium, in the
// engine's coordinates, and the first-order derivatives of qdd.
struct Linearization {
  Eigen::MatrixXd M;          // mass matrix at the equilibrium
  Eigen::MatrixXd stiffness;  // S = K + G
  Eigen::MatrixXd damping;    // B
  Eigen::MatrixXd dqdd_dq;    // = -M^-1 S
  Eigen::MatrixXd dqdd_dqd;   // = -M^-1 B
};

// The size budget of the dense linearisation and its modes (core/size_budget.hpp):
// n x n matrices and a dense eigen-decomposition of the 2n x 2n state matrix,
// O(n^3) time. Throws InputError unless n <= max_dense_dof and the state matrix
// fits the memory budget. The linearisations below check it first.
void check_dense_size(Eigen::Index n);

// From relative_chain_matrices (fixed-pivot planar chain).
Linearization linearize_analytic(const WhipSpec& whip, double gravity = standard_gravity);

// Step sizes of the engine's central differences.
struct LinearizeOptions {
  // Positions: relative error = truncation C h^2 + round-off eps |terms| / (h |J|).
  // Measured on the fitted 25-node whip, C ~ 18 (the truncation is 1.8e-7 at
  // h = 1e-4, 1.8e-9 at 1e-5: exactly h^2); at a general equilibrium the terms
  // are ~ |J| rad, so round-off ~ eps / h; the optimum (eps / 2C)^(1/3) ~ 1.4e-6.
  // At h = 1e-6 both are ~ 1e-10 or less (measured: 2e-11 at N = 25, 2e-12 at
  // N = 3, against the analytic matrices; at rest the terms vanish with h, so
  // round-off is ~ eps there).
  double position_step = 1e-6;  // rad
  // Velocities: at fixed q, qdd is affine + exactly quadratic in qd (Coriolis),
  // and a central difference cancels the quadratic part exactly, so only
  // round-off eps |terms| / h remains: a larger step is better.
  double velocity_step = 1e-3;  // rad/s
};

// Central differences of aba() about (q0, qd0) with applied torques tau0
// (an equilibrium: aba(q0, qd0, tau0) = 0; not checked), in the tangent
// coordinates of dynamics/configuration.hpp (size nv; the hinge angles
// themselves for hinge trees). M is crba(q0);
// stiffness and damping are -M dqdd_dq and -M dqdd_dqd. Throws
// LinearizationError on a singular state. 4 nv aba calls.
Linearization linearize_engine(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                               const Eigen::VectorXd& tau0, const LinearizeOptions& options = {});
// About the rest state (neutral_configuration, qd = tau = 0: hanging straight down).
Linearization linearize_engine(const Model& model, const LinearizeOptions& options = {});

// The state matrix A = [0 I; dqdd_dq dqdd_dqd] (eq. 5.1, A.20), x = (q, qd).
Eigen::MatrixXd state_matrix(const Linearization& lin);

struct Mode {
  double frequency_hz = 0.0;   // Im(lambda) / 2 pi (the damped frequency)
  double decay_time_s = 0.0;   // -1 / Re(lambda); +inf when undamped
  double damping_ratio = 0.0;  // -Re(lambda) / |lambda|
  std::complex<double> eigenvalue;  // the one with Im > 0
  Eigen::VectorXd shape;       // q part of the eigenvector, largest entry = 1 (real part)
  bool undamped = false;
};

struct ModalAnalysis {
  std::vector<Mode> modes;                // underdamped, ascending frequency
  std::vector<double> real_eigenvalues;   // overdamped (and unstable) ones, ascending
  bool undamped = false;                  // B = 0: solved as the symmetric problem (S, M)
};

// Undamped (B = 0 within 1e-12 sqrt(|S| |M|)): generalised symmetric eigenproblem
// S phi = omega^2 M phi, lambda = +-i omega (omega^2 < 0 gives a real pair).
// Otherwise the real eigen-decomposition of the state matrix A. An eigenvalue
// with |Im| <= 1e-10 |lambda| counts as real.
ModalAnalysis modal_analysis(const Linearization& lin);

}  // namespace whip
