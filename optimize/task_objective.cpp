#include "optimize/task_objective.hpp"

namespace whip {

Objective task_objective(const WhipTask& task) {
  const WhipTask* t = &task;
  return [t](const Eigen::VectorXd& x, bool& ok) {
    const TaskEvaluation e = t->evaluate(x);
    ok = e.ok;
    return e.objective;  // L* or -tip_speed_max; a failed evaluation carries failed_evaluation_penalty
  };
}

}  // namespace whip
