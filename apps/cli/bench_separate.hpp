// `whip bench`'s separate-process method: each engine's controlled step timed
// in its own process (this executable, run again as `bench --engine-alone
// ENGINE`), so neither engine's caches, branch predictors or allocations touch
// the other's, and the ratio no longer depends on how the two share a process.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace whip::cli {

// The child's side: {"planar": us, "spatial": us} for `engine` ("whip" or
// "mujoco"; null entries for mujoco when it is not built in).
nlohmann::json engine_alone_rows(const std::string& engine, int repeats, long steps);
// The parent's side: per model {whip_us, mujoco_us, speedup} from one child per
// engine; null when MuJoCo is not built in or a child failed.
nlohmann::json separate_process_rows(int repeats, long steps);
// Their table (or one line saying why there is none).
void print_separate_rows(const nlohmann::json& rows);

}  // namespace whip::cli
