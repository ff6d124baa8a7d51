#include "integrators/work_precision.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/builders.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/kinematics.hpp"
#include "integrators/run_loop.hpp"
#include "integrators/simulation.hpp"

namespace whip {

void WorkPrecisionCase::validate() const {
  if (nodes < 1) throw InputError(fmt::format("nodes = {}: expected an integer >= 1", nodes));
  if (!(std::abs(angle) <= max_state_value))
    throw InputError(fmt::format("angle = {}: expected a finite angle |A| <= {:g} rad", angle, max_state_value));
  check_positive(duration, "duration =");
  check_positive(sample_rate, "sample rate =");
}

WorkPrecisionConfig work_precision_config(const std::string& label, double h, double rtol, double atol) {
  WorkPrecisionConfig c;
  c.label = label;
  if (label == "cvode-bdf" || label == "cvode-adams") {
    c.options.kind = IntegratorKind::cvode;
    c.options.adams = label == "cvode-adams";
    c.options.rtol = rtol;
    c.options.atol = atol;
  } else if (label == "cvode") {
    throw InputError("integrator 'cvode': expected cvode-bdf or cvode-adams");
  } else {
    c.options.kind = parse_integrator(label);  // throws on an unknown name
    c.options.dt = h;
  }
  c.options.validate();
  return c;
}

Model work_precision_model(const WorkPrecisionCase& c) {
  c.validate();
  return build_model(WhipSpec::uniform(c.nodes, c.length, c.mass, c.stiffness, c.damping), ArmKind::none);
}

WorkPrecisionRun run_work_precision(const Model& model, const WorkPrecisionCase& c, const WorkPrecisionConfig& config,
                                    int repeats) {
  c.validate();
  const int n = model.nv;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd qd0 = Eigen::VectorXd::Zero(n);
  q0[0] = c.angle;
  WorkPrecisionRun run;
  run.config = config;

  // Timed bare runs: the integrator is built outside the clock.
  run.wall_s = std::numeric_limits<double>::infinity();
  double spent = 0.0;
  Data data(model);
  for (int r = 0; r < std::max(1, repeats) && (r == 0 || spent < 1.0); ++r) {
    auto integrator = make_integrator(model, Inputs{}, config.options);
    RunLoop loop(*integrator, config.options.divergence);
    const auto start = std::chrono::steady_clock::now();
    const bool ok = loop.start(0.0, q0, qd0) && loop.advance_to(c.duration, true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spent += wall;
    ++run.repeats;
    run.wall_s = std::min(run.wall_s, wall);
    if (!ok) {
      run.ok = false;
      run.message = loop.failure().message;
      run.stats = integrator->stats();
      return run;
    }
    if (r == 0) {
      run.stats = integrator->stats();
      forward_kinematics(model, data, integrator->q());
      run.tip = tip_position(model, data);
    }
  }

  // The energy error, sampled (outside the timing).
  SimulationOptions so;
  so.duration = c.duration;
  so.sample_rate = c.sample_rate;
  Simulator sim(model, Inputs{}, config.options);
  const SimulationResult res = sim.run(q0, qd0, so);
  if (!res.ok()) {
    run.ok = false;
    run.message = res.failure->message;
    return run;
  }
  const Trajectory& tr = res.trajectory;
  const double e0 = tr.total_energy(0);
  const double rest = energy(model, data, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)).total();
  for (int row = 0; row < tr.rows; ++row)
    run.max_energy_error = std::max(run.max_energy_error, std::abs(tr.total_energy(row) - e0));
  run.max_energy_error_rel = run.max_energy_error / std::abs(e0);
  run.max_energy_error_dynamic = run.max_energy_error / std::abs(e0 - rest);
  return run;
}

int cheapest_reaching(const std::vector<WorkPrecisionRun>& runs, const std::string& label, double target) {
  int best = -1;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const WorkPrecisionRun& r = runs[i];
    if (r.config.label != label || !r.ok || !(r.tip_error <= target)) continue;
    if (best < 0 || r.wall_s < runs[static_cast<std::size_t>(best)].wall_s) best = static_cast<int>(i);
  }
  return best;
}

}  // namespace whip
