// `whip wrist`: the planar-wrist arm (docs/wrist.md). With --params, the arm
// joints' shares of the handle's speed at t* of that movement (any arm); with --locked,
// the locked-wrist limit (L* at a planar movement, the wrist straight, as the
// wrist stiffness rises) against the 2-joint arm with the hand welded on.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/task_options.hpp"
#include "apps/studies/wrist_study.hpp"
#include "optimize/result_json.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

struct WristOptions {
  TaskCliOptions task;
  std::string params;
  bool locked = false;
  std::string stiffness = "0,1.21,12.1,121";
  bool zero_hand = false;
  double inertia_scale = 1.0;
  bool json = false;
  bool quiet = false;
};

void run_share(const WristOptions& o) {
  const ResolvedTask r = resolve_task(o.task);
  const Eigen::VectorXd p = parse_vector(o.params, "--params", r.task->parameter_count(), "the movement's parameters");
  const studies::HandSpeedShare s = studies::hand_speed_share(*r.task, p);
  nlohmann::json j = minimum_json(s.evaluation.L_star, s.evaluation.t_star);
  j.update({{"hand_speed", s.hand_speed},
            {"share", s.share},
            {"joint_speed", s.joint_speed},
            {"q_arm", std::vector<double>(s.q_arm.data(), s.q_arm.data() + s.q_arm.size())},
            {"qd_arm", std::vector<double>(s.qd_arm.data(), s.qd_arm.data() + s.qd_arm.size())}});
  if (o.json) {
    print_json(j);
    return;
  }
  fmt::print("L* = {:.6f} m at t* = {:.4f} s; handle speed {:.4f} m/s\n", s.evaluation.L_star, s.evaluation.t_star,
             s.hand_speed);
  const std::vector<std::string>& names = r.model->joint_names;
  for (std::size_t k = 0; k < s.share.size(); ++k)
    fmt::print("{:<12} share {:+.4f}  |v_j| {:.4f} m/s  q {:+.4f} rad  qd {:+.4f} rad/s\n", names[k], s.share[k],
               s.joint_speed[k], s.q_arm[static_cast<Eigen::Index>(k)], s.qd_arm[static_cast<Eigen::Index>(k)]);
}

void run_locked(const WristOptions& o) {
  const std::string preset = o.task.model.preset.value_or("fitted");
  const studies::TaskSetupOptions base = task_setup_options(o.task);
  ArmSpec arm;
  if (o.zero_hand) {  // the hand's length and mass 0; its own rotational inertia kept (0 would be singular)
    arm.hand_mass = 0.0;
    arm.hand_length = 0.0;
    arm.hand_com = 0.0;
  }
  if (!(o.inertia_scale >= 0.0)) throw InputError(fmt::format("--hand-inertia-scale {}: expected >= 0", o.inertia_scale));
  arm.hand_inertia *= o.inertia_scale;
  const Eigen::VectorXd p = o.params.empty() ? thesis_optimum("planar", preset, 1).params_vector()
                                             : parse_vector(o.params, "--params", 5, "the planar single movement's 5");
  const std::vector<double> ks = parse_distinct_list(o.stiffness, "--wrist-stiffnesses");
  for (double k : ks)
    if (!(k >= 0.0)) throw InputError(fmt::format("--wrist-stiffnesses item {}: expected a stiffness >= 0", k));
  const studies::LockedWrist r = studies::locked_wrist(base, preset, arm, ks, p);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    nlohmann::json j = optimum_json(row.ok ? std::optional<double>(row.L_star) : std::nullopt);
    j.update({{"k_wrist", row.stiffness}, {"minus_welded", row.L_star - r.L_star_welded},
              {"max_wrist_angle", row.max_wrist_angle}, {"ok", row.ok}, {"message", row.message}});
    rows.push_back(j);
  }
  if (o.json) {
    print_json(nlohmann::json{{"L_star_welded", r.L_star_welded}, {"rows", rows}});
    return;
  }
  fmt::print("2-joint arm, hand welded on: L* = {:.9f} m (dt = {:g})\n", r.L_star_welded, base.integrator.dt);
  fmt::print("| k_w [N m/rad] | L* [m] | L* - welded [m] | max abs(q_wrist) [rad] |\n|---|---|---|---|\n");
  for (const auto& row : r.rows) {
    if (!row.ok) {
      fmt::print("| {:g} | failed: {} | | |\n", row.stiffness, row.message);
      continue;
    }
    fmt::print("| {:g} | {:.9f} | {:+.3e} | {:.3e} |\n", row.stiffness, row.L_star, row.L_star - r.L_star_welded,
               row.max_wrist_angle);
  }
}

}  // namespace

void register_wrist(CLI::App& app) {
  auto o = std::make_shared<WristOptions>();
  CLI::App* sub = app.add_subcommand("wrist", "The planar-wrist arm: joints' shares of the hand speed at t*, or "
                                              "the locked-wrist limit (docs/wrist.md)");
  add_task_options(*sub, o->task);
  const char* g = "Wrist";
  sub->add_option("--params", o->params,
                  "Movement parameters (with --locked: the planar single movement's 5, default the thesis optimum)")
      ->type_name("LIST")
      ->group(g);
  sub->add_flag("--locked", o->locked, "The locked-wrist limit table instead of the shares")->group(g);
  sub->add_option("--wrist-stiffnesses", o->stiffness,
                  "--locked: one row for each wrist stiffness in LIST [N m/rad] " + default_note(o->stiffness))
      ->type_name("LIST")
      ->group(g);
  sub->add_option("--stiffness-list", o->stiffness)->group("");  // deprecated spelling of --wrist-stiffnesses, hidden
  sub->add_flag("--zero-hand", o->zero_hand, "--locked: a hand of zero length and mass (its inertia kept)")->group(g);
  add_number_option(*sub, "--hand-inertia-scale", o->inertia_scale, "--locked: the hand's inertia about its COM times this")
      ->type_name("FLOAT")
      ->group(g);
  add_json_flag(*sub, o->json, "{L_star, t_star, shares, ...} ({L_star_welded, rows} with --locked)");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o, sub] {
    for (const char* name : {"--wrist-stiffnesses", "--stiffness-list", "--zero-hand", "--hand-inertia-scale"})
      if (!o->locked && sub->get_option(name)->count() > 0)
        throw InputError(fmt::format("{} without --locked: expected --locked as well (no effect without it)", name));
    if (o->locked)
      run_locked(*o);
    else
      run_share(*o);
  });
}

}  // namespace whip::cli
