// The whip task as an optimiser's objective: x -> (L*, ok). A failed
// evaluation (divergence, singular pose) returns failed_evaluation_penalty with
// ok = false. Safe to call from several threads at once (WhipTask::evaluate is).
#pragma once
#include "optimize/optimizer.hpp"
#include "optimize/whip_task.hpp"

namespace whip {

// The objective refers to `task`, which must outlive it.
Objective task_objective(const WhipTask& task);

}  // namespace whip
