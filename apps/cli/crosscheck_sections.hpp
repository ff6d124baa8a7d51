// The sections of `whip crosscheck --suite` (MuJoCo builds only): each runs
// its acceptance cases, prints its table unless `json`, and returns its rows;
// `pass` is cleared when an acceptance case fails.
#pragma once
#if WHIP_WITH_MUJOCO
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_cli.hpp"

namespace whip::cli {

// Acceptance bounds (docs/mujoco-crosscheck.md).
constexpr double kDynamicsTol = 1e-9, kEnergySeriesTol = 1e-8, kTipTol = 1e-6, kLStarTol = 1e-5;
constexpr double kSpeedupAccept = 5.0;

inline void say(bool json, const std::string& line) {
  if (!json) fmt::print("{}\n", line);
}

// 1. qacc, M and energy against MuJoCo at random states on six models.
nlohmann::json dynamics_section(const CrosscheckOptions& options, bool& pass);
// 2. The release study (ch. 4) in both engines.
nlohmann::json release_section(const CrosscheckOptions& options, double h, bool& pass);

}  // namespace whip::cli
#endif
