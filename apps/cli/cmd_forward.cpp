// `whip forward`: joint accelerations qdd = ABA(q, qd, tau).
#include <cmath>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/output_flags.hpp"
#include "core/data.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"

namespace whip::cli {
namespace {

struct ForwardOptions {
  ModelOptions model;
  std::string q, qd, tau;
  bool json = false;
  bool quiet = false;
};

void run_forward(const ForwardOptions& o) {
  const Model model = resolve_model(o.model).build();
  const Eigen::VectorXd q = parse_vector(o.q, "--q", model.nq);
  check_configuration(model, q, "--q");
  const Eigen::VectorXd qd = parse_vector(o.qd, "--qd", model.nv);
  const Eigen::VectorXd tau = o.tau.empty() ? Eigen::VectorXd::Zero(model.nv) : parse_vector(o.tau, "--tau", model.nv);

  Data data(model);
  if (aba(model, data, q, qd, tau) == Status::singular) {
    const int j = data.singular_joint;
    const std::string name = (j >= 0 && j < model.nv) ? model.joint_names[static_cast<std::size_t>(j)] : "?";
    throw NumericalError(fmt::format("singular state at joint {} '{}': the articulated inertia vanishes", j, name));
  }
  for (int i = 0; i < model.nv; ++i)
    if (!std::isfinite(data.qdd[i]))
      throw NumericalError(fmt::format("qdd of joint {} '{}' is {}: the dynamics diverged", i,
                                       model.joint_names[static_cast<std::size_t>(i)], data.qdd[i]));

  if (o.json) {
    nlohmann::json j = {{"dof", model.nv},
                        {"joints", model.joint_names},
                        {"qdd", std::vector<double>(data.qdd.data(), data.qdd.data() + model.nv)}};
    print_json(j);
    return;
  }
  fmt::print("{:>5}  {:<14}{:>16}\n", "joint", "name", "qdd [rad/s^2]");
  for (int i = 0; i < model.nv; ++i)
    fmt::print("{:>5}  {:<14}{:>16.9g}\n", i, model.joint_names[static_cast<std::size_t>(i)], data.qdd[i]);
}

}  // namespace

void register_forward(CLI::App& app) {
  auto o = std::make_shared<ForwardOptions>();
  CLI::App* sub = app.add_subcommand("forward", "Forward dynamics: joint accelerations qdd from q, qd and tau (ABA)");
  add_model_options(*sub, o->model);
  sub->add_option("--q", o->q,
                  "Configuration, LIST of nq numbers: joint angles [rad] (relative), and a unit quaternion w, x, y, z "
                  "per direction node")
      ->type_name("LIST")
      ->required();
  sub->add_option("--qd", o->qd, "Joint velocities, LIST of DOF numbers [rad/s]")->type_name("LIST")->required();
  sub->add_option("--tau", o->tau, "Applied joint torques, LIST of DOF numbers [N m] (default: all zero)")->type_name("LIST");
  add_json_flag(*sub, o->json, "{dof, joints, qdd}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_forward(*o); });
}

}  // namespace whip::cli
