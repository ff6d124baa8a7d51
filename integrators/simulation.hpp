// The simulator: advances any model under its inputs with a chosen integrator
// and records samples at a requested rate. Divergence stops the run with an
// error status and a message naming the time; a failed sample is never
// recorded, so no NaN is ever written. The detector covers
//   - a non-finite state or |qd_i| > max_velocity (checked every step);
//   - a singular ABA pivot, a failed Newton or CVODE solve;
//   - an energy-balance violation, checked at every sample, in the pivot's frame:
//       r(t) = E_rel(t) - E_rel(0) - int_0^t P dt,  P = tau.qd - qd^T B qd - a_base . P_rel,
//     where E_rel is the energy with the pivot velocity removed and -a_base . P_rel the
//     power of the base motion's inertial force (the same balance as the inertial
//     E = T + V with the pivot force's power; identical whenever the pivot is at rest).
//     Divergence when |r| > energy_tolerance * S with the energy scale
//       S = sum_i m_i |g| |c_i(q = 0)| + T(0) + V_spring(0) + int_0^t |P| dt.
//     A healthy scheme leaves |r|/S far below 1e-2 (its energy error); an unstable one
//     drives it towards 1 (the explicit-damping ablation dissipates ~1e6 W while its
//     energy stays finite), so the default 0.05 separates the two.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/integrator.hpp"

namespace whip {

struct SimulationOptions {
  double t0 = 0.0;
  double duration = 1.0;
  double sample_rate = 50.0;        // Hz; samples at t0 + j / rate, and at t0 + duration
  double energy_tolerance = 0.05;   // <= 0 disables the energy-balance check
  void validate() const;
};

enum class SimulationStatus { ok, diverged, singular, solver_failure };

// One row per sample: t, q_1..q_nq, qd_1..qd_nv, kinetic, gravity, spring, total, tip x, y, z
// (nq = nv for hinge trees; a direction node's q is d_x, d_y, d_z).
// Energies are inertial (the pivot's velocity and height included), gravity is
// sum m g z with z = 0 at the pivot's rest position; the tip is in the world.
struct Trajectory {
  int nv = 0;
  int nq = 0;
  int rows = 0;
  Eigen::MatrixXd samples;
  std::vector<std::string> q_names;  // CSV names of the q columns (configuration_names)
  int col_q(int i) const { return 1 + i; }
  int col_qd(int i) const { return 1 + nq + i; }
  int col_kinetic() const { return 1 + nq + nv; }
  int col_gravity() const { return 2 + nq + nv; }
  int col_spring() const { return 3 + nq + nv; }
  int col_total() const { return 4 + nq + nv; }
  int col_tip() const { return 5 + nq + nv; }
  int cols() const { return 8 + nq + nv; }
  double t(int row) const { return samples(row, 0); }
  double total_energy(int row) const { return samples(row, col_total()); }
};

// CSV with a header line.
void write_csv(std::ostream& out, const Trajectory& trajectory);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::ok;
  std::string message;  // empty when ok
  double failure_time = 0.0;
  Trajectory trajectory;
  IntegratorStats stats;
  double wall_s = 0.0;
  double max_balance = 0.0;  // max |r| / S over the samples
  bool ok() const { return status == SimulationStatus::ok; }
};

class Simulator {
 public:
  Simulator(const Model& model, Inputs inputs, const IntegratorOptions& options);
  SimulationResult run(const VectorRef& q0, const VectorRef& qd0, const SimulationOptions& options);
  Integrator& integrator() { return *integrator_; }

 private:
  const Model* model_;
  std::shared_ptr<const BaseMotion> base_;
  std::unique_ptr<Integrator> integrator_;
  Data data_;
  double gravity_scale_ = 0.0;
};

}  // namespace whip
