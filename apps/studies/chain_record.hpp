// The record the spectrum and decay experiments analyse: a planar whip on a
// fixed pivot, simulated from rest or a released angle and sampled uniformly.
#pragma once
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "core/error.hpp"
#include "core/presets.hpp"
#include "integrators/simulation.hpp"

namespace whip {

// A diverged run, no spectral peak, a failed fit: a numerical failure (exit 3).
class AnalysisError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

// The longest record the experiments accept (every sample stores the whole
// state: 1e7 samples of the 3-node chain are 1.1 GB).
constexpr double max_record_samples = 1e7;

// Throws InputError unless `config` is a planar whip on a fixed pivot (--arm none).
void require_fixed_pivot_chain(const ModelConfig& config, const std::string& experiment);

// A fixed-step integrator must land on every sample: 1 / (rate h) an integer
// (to 1e-9), else the samples would be unevenly spaced. Throws InputError.
void check_uniform_sampling(const IntegratorOptions& integrator, double sample_rate);

// Samples at j / rate for j = 0 .. duration * rate. Throws AnalysisError with
// the simulator's message (which names the time) when the run fails.
SimulationResult simulate_record(const Model& model, Inputs inputs, const IntegratorOptions& integrator,
                                 const Eigen::VectorXd& q0, double duration, double sample_rate);

}  // namespace whip
