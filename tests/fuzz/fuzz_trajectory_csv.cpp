// libFuzzer target for the trajectory-CSV reader (apps/studies/trajectory_csv.hpp)
// that `whip animate` checks its input with. Any input must give a table or
// throw whip::InputError. Seeds: tests/fuzz/corpus_trajectory.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "apps/studies/trajectory_csv.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    const whip::studies::TrajectoryTable table = whip::studies::parse_trajectory_csv(in, "fuzz");
    (void)table.column("tip_x");
  } catch (const whip::InputError&) {
  }
  return 0;
}
