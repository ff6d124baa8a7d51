#include "apps/studies/chain_record.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {

void require_fixed_pivot_chain(const ModelConfig& config, const std::string& experiment) {
  if (config.arm != ArmKind::none || config.whip.spatial)
    throw InputError(fmt::format("{} with arm '{}'{}: expected a planar whip on a fixed pivot (arm none, not spatial)",
                                 experiment, to_string(config.arm), config.whip.spatial ? " and a spatial whip" : ""));
}

void check_uniform_sampling(const IntegratorOptions& io, double sample_rate) {
  if (io.kind == IntegratorKind::cvode) return;  // CVODE interpolates to any time
  const double steps = 1.0 / (sample_rate * io.dt);
  if (!(steps >= 1.0 - 1e-9) || std::abs(steps - std::round(steps)) > 1e-9 * steps)
    throw InputError(fmt::format("step {} with sample rate {}: expected a step that divides the sample period {} s",
                                 io.dt, sample_rate, 1.0 / sample_rate));
}

SimulationResult simulate_record(const Model& model, Inputs inputs, const IntegratorOptions& io,
                                 const Eigen::VectorXd& q0, double duration, double sample_rate) {
  check_uniform_sampling(io, sample_rate);
  SimulationOptions so;
  so.duration = duration;
  so.sample_rate = sample_rate;
  Simulator sim(model, std::move(inputs), io);
  SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(model.nv), so);
  if (!r.ok()) throw AnalysisError(r.failure->message);
  return r;
}

}  // namespace whip
