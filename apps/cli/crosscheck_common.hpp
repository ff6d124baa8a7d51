// Shared pieces of the `whip crosscheck` reports (MuJoCo builds only).
#pragma once
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_cli.hpp"
#include "apps/cli/head_to_head.hpp"
#include "apps/mujoco/mj_crosscheck.hpp"

namespace whip::cli {

// The step h; throws InputError unless the integrator is semi-implicit Euler.
double crosscheck_step(const IntegratorCliOptions& options);
mujoco::StateDraw state_draw(const CrosscheckOptions& options);
// Steps per 50 Hz energy sample (the release study's rate); h must divide 0.02 s.
long release_sample_every(double h);
// --params, or the thesis's optimum for the task's preset and target.
Eigen::VectorXd crosscheck_params(const CrosscheckOptions& options, const WhipTask& task);

void add_dynamics(nlohmann::json& j, const mujoco::DynamicsCheck& c);
void add_release(nlohmann::json& j, const mujoco::ReleaseCheck& c, double duration);
void add_task(nlohmann::json& j, const mujoco::TaskCheck& c);
void add_timing(nlohmann::json& j, const std::optional<HeadToHead>& t);  // null values when skipped

}  // namespace whip::cli
