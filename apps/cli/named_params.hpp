// --params LIST | thesis | authors (evaluate, sensitivity): the movement's
// parameters as numbers, table 8.2's optimum for --target-index 1..3
// (optimize/thesis_data.hpp) or the authors' later movement for 1..6
// (optimize/authors_data.hpp).
#pragma once
#include <optional>
#include <string>

#include <Eigen/Core>

#include "apps/cli/task_options.hpp"

namespace whip::cli {

struct TaskParams {
  Eigen::VectorXd params;
  std::string source;                   // "list", "thesis" or "authors"
  std::optional<double> thesis_L_star;  // table 8.2's L*, for --params thesis
};

// InputError (exit 2) naming the value for a list of the wrong length, a named
// movement on a task that has none (planar, another family; thesis with
// --target) or a target index without one.
TaskParams task_params(const std::string& arg, const WhipTask& task, const TaskCliOptions& options);

}  // namespace whip::cli
