#include "apps/mujoco/mj_suite.hpp"

#include <cmath>

namespace whip::mujoco {

const std::vector<DynamicsCase>& suite_dynamics_cases() {
  static const std::vector<DynamicsCase> cases = {
      {"planar fitted, fixed pivot", "fitted", "none", false, {}, "", true},
      {"planar fitted + arm", "fitted", "planar", false, {}, "", true},
      {"planar short + arm", "short", "planar", false, {}, "", true},
      {"spatial fitted r=0.012, fixed pivot", "fitted", "none", true, {}, "", true},
      {"spatial fitted r=0.012 + arm", "fitted", "spatial", true, {}, "", true},
      {"spatial fitted + ball shoulder", "fitted", "spatial", true, {}, "ball", true},
      {"spatial fitted r=0 + arm (stress)", "fitted", "spatial", true, 0.0, "", false}};
  return cases;
}

bool dynamics_accepted(const DynamicsCheck& c, const SuiteTolerances& t) {
  return c.qacc_max_rel_err <= t.dynamics && c.mass_matrix_max_rel_err <= t.dynamics;
}

Eigen::VectorXd ReleaseCase::q0(const Model& model) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv);
  q[0] = angle;
  return q;
}

bool release_accepted(const ReleaseCheck& c, const SuiteTolerances& t) {
  return c.energy_max_rel_err <= t.energy_series;
}

bool task_acceptance_case(const ThesisOptimum& o) {
  return (o.task == "planar" && (o.whip == "fitted" || o.whip == "short")) || (o.task == "spatial" && o.target == 1);
}

bool task_accepted(const TaskCheck& c, const SuiteTolerances& t) {
  return c.tip_diff_1s_m <= t.tip && std::abs(c.L_star_ours - c.L_star_mujoco) <= t.L_star;
}

const std::vector<TimingCase>& suite_timing_cases() {
  static const std::vector<TimingCase> cases = {{"planar fitted N=25 + arm", "planar", 1},
                                                {"spatial fitted N=25 + arm", "spatial", 1}};
  return cases;
}

}  // namespace whip::mujoco
