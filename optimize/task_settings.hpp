// The canonical text of a whip task's resolved settings, hashed into the
// provenance of its result files (core/io/provenance.hpp): equal settings give
// equal text. The model enters as its full-precision MJCF export (every mass,
// length, inertia, axis, spring and damper); then the task's timing, target,
// gains and integrator.
#pragma once
#include <string>

#include "optimize/optimizer.hpp"
#include "optimize/whip_task.hpp"

namespace whip {

std::string model_settings_text(const Model& model);
// One line: the integrator, its step or tolerances and its divergence policy.
std::string integrator_settings_text(const IntegratorOptions& integrator);
std::string task_settings_text(const WhipTask& task);
// The task and the optimiser's algorithm and seed. The evaluation budget is
// left out on purpose: a resumed run may continue with a larger one.
std::string optimization_settings_text(const WhipTask& task, const OptimizerOptions& optimizer);

}  // namespace whip
