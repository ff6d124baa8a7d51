#include "optimize/objective_kind.hpp"

#include "core/error.hpp"

namespace whip {

TaskObjectiveKind parse_task_objective(const std::string& name) {
  if (name == "L-star") return TaskObjectiveKind::L_star;
  if (name == "tip-speed") return TaskObjectiveKind::tip_speed;
  if (name == "hit") return TaskObjectiveKind::hit;
  throw InputError("objective '" + name + "': expected L-star, tip-speed or hit");
}

const char* to_string(TaskObjectiveKind kind) {
  switch (kind) {
    case TaskObjectiveKind::tip_speed: return "tip-speed";
    case TaskObjectiveKind::hit: return "hit";
    default: return "L-star";
  }
}

}  // namespace whip
