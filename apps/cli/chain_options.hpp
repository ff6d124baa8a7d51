// The chain of the energy and work-precision studies (`whip energy`,
// `whip integrators`) from the shared model options: a uniform planar whip on
// a fixed pivot. --nodes/--length/--mass/--stiffness/--damping set it directly;
// --whip NAME or --model FILE take node 1's l, m, k, b of that whip (every node
// must be the same), with the explicit values overriding them. Options that
// describe another kind of model (--spatial, --arm other than none, a node
// radius, a non-uniform file) are refused with one line naming them.
#pragma once
#include <optional>
#include <string>

#include "apps/cli/model_options.hpp"

namespace whip::cli {

struct ChainValues {
  std::optional<int> nodes;  // the whip's N (a preset's or file's, or --nodes)
  std::optional<double> length, mass, stiffness, damping;
};

// `command` names the command in errors ("energy").
ChainValues chain_values(const ModelOptions& options, const std::string& command);

}  // namespace whip::cli
