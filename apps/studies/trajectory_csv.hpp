// The reader of the task's trajectory CSV (`whip evaluate --trajectory`, written
// by task_study.cpp): '#' provenance lines, one header line of unique column
// names starting with t and holding tip_x, tip_y and tip_z, then rows of as many
// finite numbers, t never decreasing. `whip animate` checks its input with it
// before a plot script sees the file; tests/fuzz/fuzz_trajectory_csv.cpp fuzzes it.
#pragma once
#include <istream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip::studies {

struct TrajectoryTable {
  std::vector<std::string> names;  // the header's columns
  Eigen::MatrixXd values;          // rows x columns
  int column(const std::string& name) const;  // -1 when absent
};

// Throws InputError naming `source`, the line and what was expected.
TrajectoryTable parse_trajectory_csv(std::istream& in, const std::string& source);
// A regular file of at most 4 GiB (InputError otherwise), parsed as above.
TrajectoryTable read_trajectory_csv(const std::string& path);

}  // namespace whip::studies
