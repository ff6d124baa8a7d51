// Sections 1 and 2 of `whip crosscheck --suite`: the dynamics on seven models
// and the release study (MuJoCo builds only).
#if WHIP_WITH_MUJOCO
#include "apps/cli/crosscheck_sections.hpp"

#include "apps/cli/crosscheck_common.hpp"
#include "apps/mujoco/mj_suite.hpp"
#include "apps/mujoco/mj_whip.hpp"
#include "core/builders.hpp"

namespace whip::cli {
namespace {

// The case's model, as the model options name it.
ModelOptions case_model(const mujoco::DynamicsCase& c) {
  ModelOptions m;
  if (!c.shoulder.empty()) m.shoulder = c.shoulder;
  m.preset = c.preset;
  m.arm = c.arm;
  m.spatial = c.spatial;
  m.node_radius = c.node_radius;
  return m;
}

}  // namespace

nlohmann::json dynamics_section(const CrosscheckOptions& o, bool& pass) {
  say(o.json, fmt::format("1. qacc (mj_forward), M (mj_fullM), energy (mjData.energy) at {} random states "
                          "(q ~ U(-pi, pi), qd ~ U(-5, 5) rad/s, tau ~ U(-1, 1) N m, cond(M) <= {:g}, seed {})",
                          o.states, o.max_cond, o.seed));
  say(o.json, fmt::format("   {:<36} {:>4} {:>6} {:>10} {:>11} {:>10} {:>11} {:>11}", "model", "DOF", "draws",
                          "max cond", "qacc err", "(at cond)", "M err", "energy err"));
  nlohmann::json rows = nlohmann::json::array();
  for (const mujoco::DynamicsCase& c : mujoco::suite_dynamics_cases()) {
    const Model model = resolve_model(case_model(c)).build();
    const mujoco::DynamicsCheck d = mujoco::check_dynamics(model, state_draw(o));
    if (c.acceptance) pass = pass && mujoco::dynamics_accepted(d);
    nlohmann::json row = {{"model", c.name}, {"dof", model.nv}, {"acceptance_case", c.acceptance}};
    add_dynamics(row, d);
    rows.push_back(row);
    say(o.json, fmt::format("   {:<36} {:>4} {:>6} {:>10.2e} {:>11.2e} {:>10.1e} {:>11.2e} {:>11.2e}", c.name, model.nv,
                            d.draws, d.max_cond, d.qacc_max_rel_err, d.qacc_worst_cond, d.mass_matrix_max_rel_err,
                            d.energy_max_rel_err));
  }
  say(o.json, fmt::format("   acceptance: qacc and M <= {:g} on all but the stress case (error ~ cond(M) eps there)",
                          mujoco::suite_tolerances.dynamics));
  return rows;
}

nlohmann::json release_section(const CrosscheckOptions& o, double h, bool& pass) {
  const mujoco::ReleaseCase release;
  const Model model = build_model(release.whip, ArmKind::none);
  const mujoco::ReleaseCheck c =
      mujoco::check_release(model, release.q0(model), release.duration, h, release_sample_every(h));
  pass = mujoco::release_accepted(c);
  say(o.json, "2. release study (ch. 4): N = 5, l = 0.1 m, m = 0.1 kg, k = b = 0, q1 = 0.3 rad, 60 s, 50 Hz samples");
  say(o.json, fmt::format("   energy series max rel. diff {:.2e}; drift (E_end - E0)/|E0|: ours {:+.6e}, MuJoCo {:+.6e}",
                          c.energy_max_rel_err, c.drift_ours, c.drift_mujoco));
  say(o.json, fmt::format("   tip diff at 1 s {:.2e} m, at 60 s {:.2e} m; end-state max |dq| {:.2e} rad", c.tip_diff_1s_m,
                          c.tip_diff_end_m, c.q_diff_end_rad));
  nlohmann::json j = {{"model", "N = 5 release, 0.3 rad"}};
  add_release(j, c, release.duration);
  return j;
}

}  // namespace whip::cli
#endif
