// Using the installed whip package: build the fitted whip (table 6.1) in the
// planar arm, run ABA once, and evaluate the thesis's optimum of the whip task.
#include <cstdio>

#include <whip/core/data.hpp>
#include <whip/core/presets.hpp>
#include <whip/dynamics/aba.hpp>
#include <whip/optimize/thesis_data.hpp>
#include <whip/optimize/whip_task.hpp>

int main() {
  using namespace whip;
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);  // 2 arm + 25 whip joints

  // Forward dynamics from rest, the arm bent: qdd = M^-1 (tau - K q - B qd - h).
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv), qd = q, tau = q;
  q[0] = 0.3;
  if (aba(model, data, q, qd, tau) != Status::ok) return 1;
  std::printf("%d DOF, qdd[0] = %.6f rad/s^2\n", model.nv, data.qdd[0]);

  // The planar whip task with complete default options, at table 7.5's optimum.
  const WhipTask task(model, TaskKind::planar, make_task_options(model, TaskKind::planar));
  const TaskEvaluation e = task.evaluate(thesis_optimum("planar", "fitted").params_vector());
  std::printf("L* = %.6f m at t* = %.4f s\n", e.L_star, e.t_star);
  return e.ok ? 0 : 1;
}
