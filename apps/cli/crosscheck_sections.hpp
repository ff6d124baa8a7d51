// The sections of `whip crosscheck --suite` (MuJoCo builds only): each runs
// the suite's cases (apps/mujoco/mj_suite.hpp: the cases and their
// tolerances), prints its table unless `json`, and returns its rows; `pass` is
// cleared when an acceptance case fails.
#pragma once
#if WHIP_WITH_MUJOCO
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_cli.hpp"

namespace whip::cli {

inline void say(bool json, const std::string& line) {
  if (!json) fmt::print("{}\n", line);
}

// 1. qacc, M and energy against MuJoCo at random states on six models.
nlohmann::json dynamics_section(const CrosscheckOptions& options, bool& pass);
// 2. The release study (ch. 4) in both engines.
nlohmann::json release_section(const CrosscheckOptions& options, double h, bool& pass);

}  // namespace whip::cli
#endif
