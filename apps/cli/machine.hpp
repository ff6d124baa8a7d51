// A one-line description of the machine and build, for performance reports.
#pragma once
#include <string>

namespace whip::cli {

std::string cpu_model();      // /proc/cpuinfo's "model name", or "unknown CPU"
std::string build_summary();  // compiler, flags that matter, MuJoCo version when built in

}  // namespace whip::cli
