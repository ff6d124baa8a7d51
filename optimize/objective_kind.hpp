// The whip task's objective kinds and their names (the task's "objective" setting).
#pragma once
#include <string>

namespace whip {

// What the task's optimiser minimises: L* (the thesis's objective), the
// negated peak tip speed (so that the minimiser maximises the speed), or the
// authors' hit objective (optimize/hit.hpp: the last nodes' distance, 0 on a hit).
enum class TaskObjectiveKind { L_star, tip_speed, hit };
// "L-star" | "tip-speed" | "hit"; InputError otherwise.
TaskObjectiveKind parse_task_objective(const std::string& name);
const char* to_string(TaskObjectiveKind kind);

}  // namespace whip
