// The acceptance suite of the MuJoCo cross-check (`whip crosscheck --suite`,
// docs/mujoco-crosscheck.md): its cases and its tolerances, here, beside the
// checks they judge (mj_crosscheck.hpp). The CLI parses the flags, resolves the
// models, runs the checks and prints; what is run and what passes is decided
// here.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "core/builders.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::mujoco {

// Acceptance bounds.
struct SuiteTolerances {
  double dynamics = 1e-9;       // qacc and M, largest relative error
  double energy_series = 1e-8;  // the release study's energy series
  double tip = 1e-6;            // the task's tip difference at 1 s [m]
  double L_star = 1e-5;         // the task's L* difference [m]
  double speedup_accept = 5.0;  // per controlled step, ours against MuJoCo's
  double speedup_goal = 8.0;
};
constexpr SuiteTolerances suite_tolerances{};

// 1. The dynamics cases: a preset whip with an arm, as the model options name
// them (preset, arm, spatial, node radius, shoulder); the stress case is
// reported, not judged (point-mass spatial nodes are singular at beta = +-pi/2).
struct DynamicsCase {
  std::string name;
  std::string preset, arm;
  bool spatial = false;
  std::optional<double> node_radius;
  std::string shoulder;  // empty: the arm's default
  bool acceptance = true;
};
const std::vector<DynamicsCase>& suite_dynamics_cases();
bool dynamics_accepted(const DynamicsCheck& c, const SuiteTolerances& t = suite_tolerances);

// 2. The release study (ch. 4): N = 5, l = 0.1 m, m = 0.1 kg, k = b = 0, the
// first joint at 0.3 rad, 60 s.
struct ReleaseCase {
  WhipSpec whip = WhipSpec::uniform(5, 0.1, 0.1, 0.0, 0.0);
  double angle = 0.3, duration = 60.0;
  Eigen::VectorXd q0(const Model& model) const;
};
bool release_accepted(const ReleaseCheck& c, const SuiteTolerances& t = suite_tolerances);

// 3. The whip task at the thesis's optima (every one is run); the acceptance
// cases are the planar fitted and short whips and the spatial target 1.
bool task_acceptance_case(const ThesisOptimum& o);
bool task_accepted(const TaskCheck& c, const SuiteTolerances& t = suite_tolerances);

// 4. The per-step timing: the fitted whip (N = 25) with the arm, planar and spatial.
struct TimingCase {
  std::string name, task;
  int target = 1;
};
const std::vector<TimingCase>& suite_timing_cases();

}  // namespace whip::mujoco
