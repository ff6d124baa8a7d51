// The simulator: advances any model under its inputs with a chosen integrator
// and records samples at a requested rate, through the one checked run loop
// (run_loop.hpp: its divergence policy is the integrator options' `divergence`).
// Divergence stops the run with the failure naming the time; a failed sample is
// never recorded, so no NaN is ever written.
#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.hpp"
#include "integrators/integrator.hpp"

namespace whip {

struct SimulationOptions {
  double t0 = 0.0;
  double duration = 1.0;
  double sample_rate = 100.0;       // Hz; samples at t0 + j / rate, and at t0 + duration (the one default: CLI, Python)
  void validate() const;
};

// One row per sample: t, q_1..q_nq, qd_1..qd_nv, kinetic, gravity, spring, total, tip x, y, z
// (nq = nv for hinge trees; a direction node's q is its quaternion w, x, y, z).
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
  std::optional<NumericalFailure> failure;  // why the run stopped early; none when ok
  Trajectory trajectory;
  IntegratorStats stats;
  double wall_s = 0.0;
  double max_balance = 0.0;  // max |r| / S over the samples
  bool ok() const { return !failure; }
  std::string message() const { return failure ? failure->message : std::string(); }  // empty when ok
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
  DivergencePolicy policy_;
};

}  // namespace whip
