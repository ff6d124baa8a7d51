// A sweep's specification (docs/sweeps.md, examples in data/sweeps/): the base
// whip task, what each point is (one evaluation, or one whole optimisation),
// and the points (a grid, a Latin hypercube or a random sample) over named
// parameters:
//   - the movement's parameters (phi_1i, ..., D: optimize/movement.hpp);
//   - gains_scale: the arm's impedance K and B scaled together (1: eq. 7.2 / 8.2);
//   - stiffness_scale: the arm's K scaled by c, its B by the spec's damping
//     rule: "proportional" (B by c, as gains_scale) or "constant-ratio" (B by
//     sqrt(c), so that the damping ratio B / sqrt(K M) stays the base's);
//   - stiffness, damping, mass: every node's k, b and m;
//   - taper: the tip node's mass over the handle node's, masses geometric in
//     between at the base whip's total mass, k and b by the task's
//     "taper_stiffness" rule (core/taper.hpp: uniform or mass-scaled);
//   - noise: motor noise, the standard deviation [rad] of a normal draw added
//     to every joint angle of the movement, from the stream (seed, point index);
//   - noise_duration: the same for every duration of the movement (D; D1 and
//     D2_extra of the two-movement family) [s], drawn after the angles' from
//     the same stream;
//   - draw: a replicate number with no effect of its own (each point has its
//     own noise stream): a grid over noise x draw repeats every noise level.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/studies/task_study.hpp"
#include "core/taper.hpp"
#include "optimize/optimizer.hpp"
#include "optimize/sweep_sample.hpp"

namespace whip::studies {

enum class SweepPointKind { evaluate, optimize };

// How the arm's B follows its K under stiffness_scale c.
enum class DampingRule { proportional, constant_ratio };
DampingRule parse_damping_rule(const std::string& name);  // throws InputError
// B's scale at K's scale c: c (proportional) or sqrt(c) (constant-ratio).
double damping_scale(DampingRule rule, double c);

struct SweepSpec {
  TaskSetupOptions task;        // the base task; task.model is the preset's
  std::string whip = "fitted";  // the preset
  TaperStiffness taper_stiffness = TaperStiffness::uniform;  // the `taper` parameter's k and b rule
  SweepPointKind point = SweepPointKind::evaluate;
  Eigen::VectorXd base;         // the movement where it is not swept (evaluate points)
  OptimizerOptions optimizer;   // optimize points: the movement is searched (for task.objective)
  PolishOptions polish;         // optimize points: the local polish after it (algorithm empty: none)
  DampingRule damping_rule = DampingRule::proportional;  // with stiffness_scale
  std::vector<SweepParameter> parameters;
  SweepSample sample;
  std::uint64_t seed = 0;       // the noise streams
  std::string canonical;        // the spec as canonical JSON (its settings hash)
};

// Throws InputError naming the source and the field: an unknown field or
// parameter, a missing field, an empty range, a negative count.
SweepSpec parse_sweep_spec(const std::string& json_text, const std::string& source);
SweepSpec load_sweep_spec(const std::string& path);

// The names a sweep may vary for this task and point kind.
std::vector<std::string> sweepable_parameters(const SweepSpec& spec);

}  // namespace whip::studies
