// The size budget (issue 23): what a run will need, computed and checked
// before it starts, so that a huge or tiny number is refused with one line
// naming the quantity and the limit (whip::InputError, exit 2), never a
// bad_alloc, a wrapped integer or a crash. The limits (docs/cli.md, "Limits"):
//   - whip nodes: 1 <= N <= max_whip_nodes, for the CLI and the model files alike;
//   - model values (lengths, masses, springs, dampers, radii): at most max_model_value;
//   - steps of one run (duration / dt): at most max_run_steps (about 40 min for
//     the fitted planar task at its measured 2.3 us a step);
//   - recorded samples (duration x sample rate): at most max_samples;
//   - one array (a trajectory table, a dense matrix, a grid): at most
//     memory_budget_bytes(), half the machine's physical memory;
//   - landscape grid points: at most max_grid_points;
//   - dense eigen-decompositions (modes): at most max_dense_dof DOF, O(n^3) time.
#pragma once
#include <cstdint>
#include <string>

namespace whip {

// The largest whip the model builders, the model-file parser and the CLI
// accept: one limit for all of them.
constexpr int max_whip_nodes = 100000;
// The largest model value (a length, mass, spring or damper, in SI units): the
// derived constants (m l^2, sums over the chain) then stay finite.
constexpr double max_model_value = 1e9;
// The smallest non-zero model value: a denormal or tiny mass (1e-320 kg) or
// length would make the derived constants underflow or the step loop crawl.
constexpr double min_model_value = 1e-9;
// The largest joint angle [rad] or rate [rad/s] of an initial state, and the
// largest applied torque [N m]: an input beyond it is a typo, not a state.
constexpr double max_state_value = 1e9;
// The largest movement parameter (an angle [rad], a duration [s], an amplitude
// or a frequency): beyond it the movement means nothing physical.
constexpr double max_movement_value = 1e3;
// The most fixed steps of one simulated run.
constexpr std::int64_t max_run_steps = 1'000'000'000;
// The most work of one study, summed over its runs: DOF x steps (about 30 min
// at the measured 60 ns per DOF and step of a planar chain). Bounds the
// multi-N energy study, the integrators' step lists and the bench's repeats.
constexpr double max_dof_steps = 3e10;
// The most samples (rows) of one recorded trajectory.
constexpr std::int64_t max_samples = 100'000'000;
// The most points of one landscape grid (each an evaluated movement, ~0.1 s).
constexpr std::int64_t max_grid_points = 10'000'000;
// The largest system a dense eigen-decomposition (whip modes) is run on:
// O(n^3) time, about 2 s at 1,000 DOF and 16 s at 2,000 (measured, one core).
constexpr int max_dense_dof = 4000;

// The one overflow check for a count written as decimal digits (a command-line
// value or a model file's integer): `text` parsed without wrapping and checked
// against 1 <= N <= limit. Throws InputError "`what` TEXT: expected an integer
// 1 <= N <= LIMIT" otherwise.
std::int64_t checked_count(const std::string& text, const std::string& what, std::int64_t limit);
// The node count N of a whip (`what`: "--nodes", "model.json: whip.nodes"), checked against max_whip_nodes.
int checked_node_count(const std::string& text, const std::string& what);

// How many intervals of `step` fit in `span` (floor(span / step), with a
// round-off slack of 1e-9), checked before a run: throws InputError naming
// `quantity` ("steps (duration / dt)") with span and step unless the count is
// finite and at most `limit`.
std::int64_t checked_intervals(double span, double step, const std::string& quantity, std::int64_t limit);

// a * b without overflow, or InputError naming `quantity`.
std::int64_t checked_product(std::int64_t a, std::int64_t b, const std::string& quantity);

// Throws InputError "`quantity` = DOF-STEPS DOF x steps: expected at most 3e+10
// (the size budget)" unless 0 <= dof_steps <= max_dof_steps (NaN included).
void check_total_work(double dof_steps, const std::string& quantity);

// The most one array may take, in bytes: half the machine's physical memory,
// or half the process's address-space limit (RLIMIT_AS, ulimit -v) when lower.
std::int64_t memory_budget_bytes();
// Throws InputError "`quantity` needs X GB (`detail`): exceeds the memory budget
// of Y GB (half this machine's memory)" when rows * cols * bytes_each exceeds
// memory_budget_bytes() (or overflows).
void check_memory(std::int64_t rows, std::int64_t cols, std::int64_t bytes_each, const std::string& quantity);

}  // namespace whip
