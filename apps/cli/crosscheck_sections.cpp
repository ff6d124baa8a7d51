// Sections 1 and 2 of `whip crosscheck --suite`: the dynamics on seven models
// and the release study (MuJoCo builds only).
#if WHIP_WITH_MUJOCO
#include "apps/cli/crosscheck_sections.hpp"

#include "apps/cli/crosscheck_common.hpp"
#include "apps/mujoco/mj_whip.hpp"
#include "core/builders.hpp"

namespace whip::cli {
namespace {

ModelOptions preset_model(const char* preset, const char* arm, bool spatial, std::optional<double> radius = {},
                          const char* shoulder = nullptr) {
  ModelOptions m;
  if (shoulder) m.shoulder = shoulder;
  m.preset = preset;
  m.arm = arm;
  m.spatial = spatial;
  m.node_radius = radius;
  return m;
}

}  // namespace

nlohmann::json dynamics_section(const CrosscheckOptions& o, bool& pass) {
  struct Case {
    const char* name;
    ModelOptions model;
    bool acceptance;  // the stress case: point-mass spatial nodes are singular at beta = +-pi/2
  };
  const Case cases[] = {{"planar fitted, fixed pivot", preset_model("fitted", "none", false), true},
                        {"planar fitted + arm", preset_model("fitted", "planar", false), true},
                        {"planar short + arm", preset_model("short", "planar", false), true},
                        {"spatial fitted r=0.012, fixed pivot", preset_model("fitted", "none", true), true},
                        {"spatial fitted r=0.012 + arm", preset_model("fitted", "spatial", true), true},
                        {"spatial fitted + ball shoulder", preset_model("fitted", "spatial", true, {}, "ball"), true},
                        {"spatial fitted r=0 + arm (stress)", preset_model("fitted", "spatial", true, 0.0), false}};
  say(o.json, fmt::format("1. qacc (mj_forward), M (mj_fullM), energy (mjData.energy) at {} random states "
                          "(q ~ U(-pi, pi), qd ~ U(-5, 5) rad/s, tau ~ U(-1, 1) N m, cond(M) <= {:g}, seed {})",
                          o.states, o.max_cond, o.seed));
  say(o.json, fmt::format("   {:<36} {:>4} {:>6} {:>10} {:>11} {:>10} {:>11} {:>11}", "model", "DOF", "draws",
                          "max cond", "qacc err", "(at cond)", "M err", "energy err"));
  nlohmann::json rows = nlohmann::json::array();
  for (const Case& c : cases) {
    const Model model = resolve_model(c.model).build();
    const mujoco::DynamicsCheck d = mujoco::check_dynamics(model, state_draw(o));
    if (c.acceptance) pass = pass && d.qacc_max_rel_err <= kDynamicsTol && d.mass_matrix_max_rel_err <= kDynamicsTol;
    nlohmann::json row = {{"model", c.name}, {"dof", model.nv}, {"acceptance_case", c.acceptance}};
    add_dynamics(row, d);
    rows.push_back(row);
    say(o.json, fmt::format("   {:<36} {:>4} {:>6} {:>10.2e} {:>11.2e} {:>10.1e} {:>11.2e} {:>11.2e}", c.name, model.nv,
                            d.draws, d.max_cond, d.qacc_max_rel_err, d.qacc_worst_cond, d.mass_matrix_max_rel_err,
                            d.energy_max_rel_err));
  }
  say(o.json, "   acceptance: qacc and M <= 1e-9 on all but the stress case (error ~ cond(M) eps there)");
  return rows;
}

nlohmann::json release_section(const CrosscheckOptions& o, double h, bool& pass) {
  const Model model = build_model(WhipSpec::uniform(5, 0.1, 0.1, 0.0, 0.0), ArmKind::none);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = 0.3;
  const mujoco::ReleaseCheck c = mujoco::check_release(model, q0, 60.0, h, release_sample_every(h));
  pass = c.energy_max_rel_err <= kEnergySeriesTol;
  say(o.json, "2. release study (ch. 4): N = 5, l = 0.1 m, m = 0.1 kg, k = b = 0, q1 = 0.3 rad, 60 s, 50 Hz samples");
  say(o.json, fmt::format("   energy series max rel. diff {:.2e}; drift (E_end - E0)/|E0|: ours {:+.6e}, MuJoCo {:+.6e}",
                          c.energy_max_rel_err, c.drift_ours, c.drift_mujoco));
  say(o.json, fmt::format("   tip diff at 1 s {:.2e} m, at 60 s {:.2e} m; end-state max |dq| {:.2e} rad", c.tip_diff_1s_m,
                          c.tip_diff_end_m, c.q_diff_end_rad));
  nlohmann::json j = {{"model", "N = 5 release, 0.3 rad"}};
  add_release(j, c, 60.0);
  return j;
}

}  // namespace whip::cli
#endif
