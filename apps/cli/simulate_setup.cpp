#include "apps/cli/simulate_setup.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/list_parse.hpp"
#include "dynamics/node_posture.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/configuration.hpp"
#include "optimize/task_settings.hpp"

namespace whip::cli {

// --angle A: the straight chain rotated by A about the fixed pivot in the x-z plane.
Eigen::VectorXd initial_angles(const SimulateOptions& o, const Model& model) {
  if (o.angle && !o.q.empty()) throw InputError("--angle and --q both given: expected one of them");
  Eigen::VectorXd q = o.q.empty() ? neutral_configuration(model) : parse_vector(o.q, "--q", model.nq);
  if (!o.q.empty()) check_configuration(model, q, "--q");
  if (!o.q.empty() || !o.angle) return q;
  if (!(std::abs(*o.angle) <= max_state_value))
    throw InputError(fmt::format("--angle {}: expected a finite angle |A| <= {:g} rad", *o.angle, max_state_value));
  if (model.summary.arm_dof > 0)
    throw InputError("--angle with an arm: expected --q LIST (the arm's and whip's joint angles)");
  turn_first_node(model, q, *o.angle);  // node 1 turned by A towards +x
  return q;
}

std::shared_ptr<BaseMotion> pivot_excitation(const SimulateOptions& o) {
  if (!o.amplitude && (o.start || o.width))
    throw InputError(fmt::format("{} without --amplitude: expected --amplitude A as well (no excitation without it)",
                                 o.start ? "--start" : "--width"));
  if (!o.amplitude) return nullptr;
  return std::make_shared<PivotExcitation>(*o.amplitude, o.start.value_or(ExcitationDefaults::start),
                                           o.width.value_or(ExcitationDefaults::width));
}

std::string simulate_settings(const SimulateOptions& o, const Model& model, const IntegratorOptions& io,
                              const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
  return model_settings_text(model) + integrator_settings_text(io) +
         fmt::format("T {} rate {} q0 {} qd0 {} pivot {} {} {}\n", o.duration, o.sample_rate, fmt::join(q0, " "),
                     fmt::join(qd0, " "), o.amplitude.value_or(0.0), o.start.value_or(ExcitationDefaults::start),
                     o.width.value_or(ExcitationDefaults::width));
}

}  // namespace whip::cli
